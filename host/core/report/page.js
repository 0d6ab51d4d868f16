// page.js — lays out the HTML report from the JSON block embedded in the page (written by
// writeReportPage, host/core/report_page.h; the format is in docs/report.md). Copied into every
// page; nothing is fetched, so the page works from file:// with no network.
//   header   the title, label / value pairs and notes
//   table    one row per object of report[rows_key], a column per page.columns, sortable
//   viewer   the pictures grouped by subject (a row of the table), one shown at full resolution:
//            zoom with pixels as blocks, pan, keys to flip layers, a split slider against another
//   figures  pictures without a subject (plots, GIFs, contact sheets); files: a link to each
"use strict";
(function () {
  const data = JSON.parse(document.getElementById("report-data").textContent);
  const page = data.page;
  const report = data.report;

  // ---- small helpers ----------------------------------------------------------------------
  function el(tag, attributes, ...children) {
    const node = document.createElement(tag);
    for (const [name, value] of Object.entries(attributes || {})) {
      if (name === "class") node.className = value;
      else if (name.startsWith("on")) node.addEventListener(name.slice(2), value);
      else node.setAttribute(name, value);
    }
    for (const child of children) node.append(child);
    return node;
  }
  // A relative file name as a URL: each path segment escaped, so "a b#1.png" still loads.
  function fileUrl(name) {
    return name.split("/").map(encodeURIComponent).join("/");
  }

  // ---- header -----------------------------------------------------------------------------
  function buildHeader() {
    const header = el("header", {}, el("h1", {}, page.title));
    const pairs = el("dl", { class: "header" });
    for (const [label, value] of page.header) pairs.append(el("div", {}, el("dt", {}, label), el("dd", {}, value)));
    header.append(pairs);
    if (page.notes.length) header.append(el("pre", { class: "notes", id: "notes" }, page.notes.join("\n")));
    return header;
  }

  // ---- table ------------------------------------------------------------------------------
  const rows = page.rows_key ? report[page.rows_key] : [];
  const rowsByName = new Map(rows.map((row) => [String(row[page.row_name]), row]));

  // The value at a dotted path; missing: a step is absent or not an object.
  function lookup(row, path) {
    let value = row;
    for (const step of path.split(".")) {
      if (value === null || typeof value !== "object" || !(step in value)) return { missing: true };
      value = value[step];
    }
    return { missing: false, value: value };
  }

  // What a cell shows and how it sorts (sort: a number, a string, or null = always last).
  function cell(row, column) {
    const found = lookup(row, column.path);
    if (found.missing) return { sort: null, text: "–", numeric: true };
    let value = found.value;
    if (value === null) return { sort: column.null_is_infinity ? Infinity : null, text: column.null_text, numeric: true };
    if (typeof value === "boolean") return { sort: value ? 1 : 0, text: value ? "yes" : "no", numeric: false };
    if (typeof value !== "number") return { sort: String(value), text: String(value), numeric: false };
    if (column.relative_to) {
      const base = rowsByName.get(column.relative_to);
      const baseValue = base ? lookup(base, column.path).value : undefined;
      if (typeof baseValue !== "number" || baseValue === 0) return { sort: null, text: "–", numeric: true };
      value /= baseValue;
    }
    value *= column.scale;
    const text = column.decimals >= 0 ? value.toFixed(column.decimals) : String(value);
    return { sort: value, text: text + column.suffix, numeric: true };
  }

  function compareCells(a, b, direction) {
    if (a.sort === null || b.sort === null) return (a.sort === null) - (b.sort === null); // nulls last
    if (typeof a.sort === "number" && typeof b.sort === "number") {
      if (a.sort === b.sort) return 0;
      return (a.sort < b.sort ? -1 : 1) * direction;
    }
    return String(a.sort).localeCompare(String(b.sort)) * direction;
  }

  const table = { body: null, heads: [], order: rows.map((_, i) => i), sortColumn: -1, direction: 1 };

  function buildTable() {
    const headRow = el("tr");
    page.columns.forEach((column, index) => {
      const th = el("th", { scope: "col", title: "sort by " + column.label, onclick: () => sortBy(index) }, column.label);
      table.heads.push(th);
      headRow.append(th);
    });
    table.body = el("tbody");
    const cells = rows.map((row) => page.columns.map((column) => cell(row, column)));
    // A column with any text in it is aligned left, numbers right.
    const text = page.columns.map((_, i) => cells.some((rowCells) => !rowCells[i].numeric));
    text.forEach((isText, i) => isText && table.heads[i].classList.add("text"));
    rows.forEach((row, index) => {
      const tr = el("tr", { "data-name": String(row[page.row_name]), "data-index": index,
        onclick: () => selectSubjectByName(tr.dataset.name) });
      cells[index].forEach((c, i) => tr.append(el("td", text[i] ? { class: "text" } : {}, c.text)));
      table.body.append(tr);
    });
    return el("table", { class: "metrics", id: "metrics" }, el("thead", {}, headRow), table.body);
  }

  // First click on a column sorts ascending, the next descending; ties keep the report's order.
  function sortBy(index) {
    table.direction = table.sortColumn === index ? -table.direction : 1;
    table.sortColumn = index;
    const column = page.columns[index];
    const cells = rows.map((row) => cell(row, column));
    table.order = rows.map((_, i) => i).sort((a, b) => compareCells(cells[a], cells[b], table.direction) || a - b);
    const trs = Array.from(table.body.children);
    for (const i of table.order) table.body.append(trs.find((tr) => Number(tr.dataset.index) === i));
    table.heads.forEach((th, i) => {
      if (i === index) th.setAttribute("aria-sort", table.direction > 0 ? "ascending" : "descending");
      else th.removeAttribute("aria-sort");
    });
  }

  // ---- viewer -----------------------------------------------------------------------------
  const subjects = []; // {name, layers: [image]} in the order the page lists them
  for (const image of page.images) {
    if (!image.subject) continue;
    let subject = subjects.find((s) => s.name === image.subject);
    if (!subject) subjects.push((subject = { name: image.subject, layers: [] }));
    subject.layers.push(image);
  }
  // Every layer name, merged from the entries' orders: a name first seen in a later entry goes
  // right after the layer it follows there ([filter, truth, heat map] + [filter, truth, twin,
  // heat map] -> filter, truth, twin, heat map).
  const layerNames = [];
  for (const subject of subjects)
    subject.layers.forEach((image, i) => {
      if (layerNames.includes(image.layer)) return;
      const after = i > 0 ? layerNames.indexOf(subject.layers[i - 1].layer) : -1;
      layerNames.splice(after + 1, 0, image.layer);
    });

  const view = {
    subject: 0, layer: 0, zoom: 1, x: 0, y: 0, width: 0, height: 0,
    split: false, splitPosition: 50, against: "", dom: {},
  };

  function currentImage() {
    return subjects[view.subject].layers[view.layer];
  }
  function imageLabel(image, withFile) {
    return image.subject + " · " + image.layer + (withFile ? " (" + image.file + ")" : "");
  }
  // The split's other side: "layer:NAME" (that layer of the entry shown) or "image:N" (page.images[N]).
  function againstImage() {
    if (view.against.startsWith("image:")) return page.images[Number(view.against.slice(6))];
    const name = view.against.slice(6);
    return subjects[view.subject].layers.find((image) => image.layer === name) || null;
  }

  function buildViewer() {
    const d = view.dom;
    d.entry = el("select", { id: "viewer-entry", title: "entry (↑ ↓ step in the table's order)", onchange: () => selectSubject(Number(d.entry.value)) });
    subjects.forEach((subject, i) => d.entry.append(el("option", { value: i }, subject.name)));
    d.layers = el("span", { class: "group" });
    d.layerButtons = layerNames.map((name) => {
      const key = keyOfLayer(name);
      const button = el("button", { type: "button", "data-layer": name, onclick: () => showLayer(name) }, name);
      if (key) button.append(" ", el("kbd", {}, key));
      d.layers.append(button);
      return button;
    });
    d.splitToggle = el("button", { type: "button", id: "split-toggle", onclick: () => setSplit(!view.split) }, "split ", el("kbd", {}, "s"));
    d.against = el("select", { id: "split-against", title: "the right-hand side of the split", onchange: () => { view.against = d.against.value; render(); } });
    const thisEntry = el("optgroup", { label: "this entry" });
    for (const name of layerNames) thisEntry.append(el("option", { value: "layer:" + name }, name));
    d.against.append(thisEntry);
    for (const subject of subjects) {
      const group = el("optgroup", { label: subject.name });
      for (const image of subject.layers) group.append(el("option", { value: "image:" + page.images.indexOf(image) }, imageLabel(image)));
      d.against.append(group);
    }
    // The split shows the truth on its right where there is one, else the second layer.
    view.against = "layer:" + (layerNames.includes("truth") ? "truth" : layerNames[Math.min(1, layerNames.length - 1)]);
    d.against.value = view.against;
    d.slider = el("input", { type: "range", id: "split-slider", min: 0, max: 100, step: 0.1, value: view.splitPosition, title: "split position",
      oninput: () => { view.splitPosition = Number(d.slider.value); render(); } });
    d.zoomText = el("span", { id: "zoom-text" });
    const toolbar = el("div", { class: "toolbar" }, d.entry, d.layers,
      el("span", { class: "group" }, d.splitToggle, d.against, d.slider),
      el("span", { class: "group" },
        el("button", { type: "button", onclick: () => zoomStep(0.5) }, "−"),
        el("button", { type: "button", onclick: () => zoomStep(2) }, "+"),
        el("button", { type: "button", onclick: () => setZoom(1) }, "1:1"),
        el("button", { type: "button", onclick: fit }, "fit ", el("kbd", {}, "z")),
        d.zoomText));
    d.base = el("img", { id: "viewer-base", alt: "", draggable: "false" });
    d.overlay = el("img", { id: "viewer-overlay", alt: "", draggable: "false" });
    d.line = el("div", { class: "split-line" });
    d.stage = el("div", { class: "stage" }, d.base, d.overlay);
    d.leftLabel = el("div", { class: "viewer-label left", id: "viewer-label" });
    d.rightLabel = el("div", { class: "viewer-label right", id: "viewer-label-right" });
    d.viewport = el("div", { class: "viewport", id: "viewport" }, d.stage, d.line, d.leftLabel, d.rightLabel);
    d.caption = el("div", { class: "caption", id: "viewer-caption" });
    d.base.addEventListener("load", onBaseLoaded);
    addPanZoom(d.viewport);
    const keys = layerNames.filter(keyOfLayer).map((name) => keyOfLayer(name) + " " + name).join(" · ");
    const help = el("div", { class: "help" }, "keys: " + (keys ? keys + " · " : "") +
      "1–9 the layers in the order of the buttons · ↑ ↓ entry (table order) · + − zoom · z fit · s split · drag to pan, wheel to zoom");
    return el("section", { class: "viewer" }, toolbar, d.viewport, d.caption, help);
  }

  function keyOfLayer(name) {
    for (const subject of subjects)
      for (const image of subject.layers) if (image.layer === name && image.key) return image.key;
    return "";
  }

  function render() {
    const d = view.dom;
    const image = currentImage();
    const url = fileUrl(image.file);
    if (d.base.getAttribute("src") !== url) d.base.setAttribute("src", url);
    d.leftLabel.textContent = imageLabel(image, true);
    d.caption.textContent = image.caption;
    d.entry.value = view.subject;
    d.layerButtons.forEach((button) => {
      const name = button.dataset.layer;
      button.disabled = !subjects[view.subject].layers.some((layer) => layer.layer === name);
      button.classList.toggle("active", name === image.layer);
    });
    const other = view.split ? againstImage() : null;
    d.overlay.hidden = d.line.hidden = d.rightLabel.hidden = !other;
    d.splitToggle.classList.toggle("active", view.split);
    if (other) {
      const otherUrl = fileUrl(other.file);
      if (d.overlay.getAttribute("src") !== otherUrl) d.overlay.setAttribute("src", otherUrl);
      d.overlay.style.clipPath = "inset(0 0 0 " + view.splitPosition + "%)";
      // In viewport pixels (a line inside the scaled stage would be scaled with it).
      d.line.style.left = view.x + (view.splitPosition / 100) * view.width * view.zoom - 1 + "px";
      d.line.style.top = Math.max(0, view.y) + "px";
      d.line.style.height = Math.max(0, view.height * view.zoom + Math.min(0, view.y)) + "px";
      d.rightLabel.textContent = imageLabel(other, true);
    }
    d.stage.style.width = view.width + "px";
    d.stage.style.height = view.height + "px";
    d.stage.style.transform = "translate(" + view.x + "px, " + view.y + "px) scale(" + view.zoom + ")";
    // Reduced, pixels as blocks would be nearest-neighbour sampling: aliasing that the image does
    // not have. Below 1x the browser's smooth downscale is used instead.
    d.stage.classList.toggle("reduced", view.zoom < 1);
    d.zoomText.textContent = view.zoom >= 1 ? view.zoom.toFixed(view.zoom % 1 ? 2 : 0) + "×" : view.zoom.toFixed(3) + "× (smoothed)";
    for (const tr of table.body ? table.body.children : [])
      tr.classList.toggle("selected", tr.dataset.name === subjects[view.subject].name);
  }

  // Keeps zoom and pan while the images keep their size (flipping); fits when the size changes.
  function onBaseLoaded() {
    const d = view.dom;
    if (d.base.naturalWidth === view.width && d.base.naturalHeight === view.height) return;
    view.width = d.base.naturalWidth;
    view.height = d.base.naturalHeight;
    fit();
  }

  function showLayer(name) {
    const index = subjects[view.subject].layers.findIndex((image) => image.layer === name);
    if (index < 0) return;
    view.layer = index;
    render();
  }
  function selectSubject(index) {
    const name = currentImage().layer;
    view.subject = index;
    const same = subjects[index].layers.findIndex((image) => image.layer === name);
    view.layer = same >= 0 ? same : 0;
    render();
  }
  function selectSubjectByName(name) {
    const index = subjects.findIndex((subject) => subject.name === name);
    if (index >= 0) selectSubject(index);
  }
  // The entries in the table's current order first (then any the table does not list).
  function stepSubject(step) {
    const names = table.order.map((i) => String(rows[i][page.row_name])).filter((name) => subjects.some((s) => s.name === name));
    for (const subject of subjects) if (!names.includes(subject.name)) names.push(subject.name);
    const at = names.indexOf(subjects[view.subject].name);
    selectSubjectByName(names[(at + step + names.length) % names.length]);
  }
  function setSplit(on) {
    view.split = on;
    render();
  }

  // Zoom keeps the point under (cx, cy) (viewport pixels) in place.
  function setZoom(zoom, cx, cy) {
    const rect = view.dom.viewport.getBoundingClientRect();
    if (cx === undefined) { cx = rect.width / 2; cy = rect.height / 2; }
    zoom = Math.min(64, Math.max(1 / 16, zoom));
    view.x = cx - (cx - view.x) * (zoom / view.zoom);
    view.y = cy - (cy - view.y) * (zoom / view.zoom);
    view.zoom = zoom;
    render();
  }
  function zoomBy(factor, cx, cy) {
    setZoom(view.zoom * factor, cx, cy);
  }
  // Keys and buttons: doubling / halving, on whole factors once enlarged (even blocks).
  function zoomStep(factor) {
    const zoom = view.zoom * factor;
    setZoom(zoom >= 1 ? Math.round(zoom) : zoom);
  }
  // The whole image in the viewport, at a whole zoom factor when it is enlarged (even blocks).
  function fit() {
    const rect = view.dom.viewport.getBoundingClientRect();
    if (!view.width || !view.height) return;
    let zoom = Math.min(rect.width / view.width, rect.height / view.height);
    if (zoom >= 1) zoom = Math.floor(zoom);
    view.zoom = zoom;
    view.x = (rect.width - view.width * zoom) / 2;
    view.y = (rect.height - view.height * zoom) / 2;
    render();
  }

  function addPanZoom(viewport) {
    let drag = null;
    viewport.addEventListener("pointerdown", (event) => {
      drag = { x: event.clientX - view.x, y: event.clientY - view.y };
      viewport.setPointerCapture(event.pointerId);
      viewport.classList.add("dragging");
    });
    viewport.addEventListener("pointermove", (event) => {
      if (!drag) return;
      view.x = event.clientX - drag.x;
      view.y = event.clientY - drag.y;
      render();
    });
    const end = () => { drag = null; viewport.classList.remove("dragging"); };
    viewport.addEventListener("pointerup", end);
    viewport.addEventListener("pointercancel", end);
    viewport.addEventListener("wheel", (event) => {
      event.preventDefault();
      const rect = viewport.getBoundingClientRect();
      zoomBy(Math.pow(2, -event.deltaY / 200), event.clientX - rect.left, event.clientY - rect.top);
    }, { passive: false });
  }

  function onKey(event) {
    if (event.ctrlKey || event.metaKey || event.altKey) return;
    const target = event.target;
    if (target instanceof HTMLSelectElement || (target instanceof HTMLInputElement && target.type !== "range")) return;
    const key = event.key;
    const layer = layerNames.find((name) => keyOfLayer(name) === key);
    if (layer) showLayer(layer);
    else if (key >= "1" && key <= "9" && Number(key) <= layerNames.length) showLayer(layerNames[Number(key) - 1]);
    else if (key === "ArrowDown" || key === "j") stepSubject(1);
    else if (key === "ArrowUp" || key === "k") stepSubject(-1);
    else if (key === "+" || key === "=") zoomStep(2);
    else if (key === "-") zoomStep(0.5);
    else if (key === "z") fit();
    else if (key === "s") setSplit(!view.split);
    else return;
    event.preventDefault();
  }

  // ---- figures and files ------------------------------------------------------------------
  function buildFigures() {
    const figures = el("div", { class: "figures" });
    for (const image of page.images.filter((image) => !image.subject)) {
      const url = fileUrl(image.file);
      figures.append(el("figure", {}, el("a", { href: url }, el("img", { src: url, alt: image.caption || image.file })),
        el("figcaption", {}, image.caption || image.file)));
    }
    return figures;
  }
  function buildFiles() {
    const list = el("ul", { class: "files", id: "files" });
    for (const name of page.files) list.append(el("li", {}, el("a", { href: fileUrl(name) }, name)));
    return list;
  }

  // ---- the page ---------------------------------------------------------------------------
  document.title = page.title;
  document.body.append(buildHeader());
  const main = el("div", { class: "main" });
  if (rows.length) main.append(el("section", { class: "table" }, buildTable()));
  if (subjects.length) main.append(buildViewer());
  document.body.append(main);
  if (page.images.some((image) => !image.subject)) document.body.append(el("h2", {}, "Figures"), buildFigures());
  if (page.files.length) document.body.append(el("h2", {}, "Files"), buildFiles());
  if (subjects.length) {
    document.addEventListener("keydown", onKey);
    window.addEventListener("resize", fit);
    // index.html#NAME opens with the entry NAME shown (a link to one filter's images).
    const fromHash = () => selectSubjectByName(decodeURIComponent(location.hash.slice(1)));
    window.addEventListener("hashchange", fromHash);
    render();
    fromHash();
  }
})();
