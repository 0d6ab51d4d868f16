// toml_read.h — reading typed, range-checked values out of a TOML document (toml++) with
// "file:line: message" errors: what scene files and the test cases' case.toml files share.
// Every reader returns false and sets ctx.error on a wrong type, a value out of range or a
// non-finite number; the message starts with the key and its value ("[camera] fov_y_deg = 190").
#pragma once

#include <toml++/toml.h>

#include <glm/glm.hpp>

#include <initializer_list>
#include <string>

namespace toml_read {

/// Where errors go: every message is "source:line: text".
struct ParseContext {
  const std::string& source;
  std::string& error;
};

/// Sets ctx.error to "source:line: message" (line 1 when unknown) and returns false.
bool fail(ParseContext& ctx, int line, const std::string& message);

/// The line a node was read from, or fallback when toml++ does not know it.
int lineOf(const toml::node& node, int fallback);

/// "a string", "an integer", ...: for "expected X, got Y" messages.
const char* typeName(const toml::node& node);

/// The value as TOML text (strings in double quotes), cut to a readable length.
std::string showValue(const toml::node& node);

/// "what = value" as messages start, the value as TOML text cut to a readable length.
std::string keyValue(const std::string& what, const toml::node& node);

/// "a, b, c".
std::string joinNames(std::initializer_list<const char*> names);

/// Rejects any key of `table` not in `allowed` ("unknown key" / "unknown table", listing the allowed).
bool checkKeys(ParseContext& ctx, const toml::table& table, const std::string& tableName,
               std::initializer_list<const char*> allowed);

bool readFloat(ParseContext& ctx, const toml::node& node, const std::string& what, float& out);
bool readInt(ParseContext& ctx, const toml::node& node, const std::string& what, int lo, int hi, int& out);
bool readBool(ParseContext& ctx, const toml::node& node, const std::string& what, bool& out);
bool readString(ParseContext& ctx, const toml::node& node, const std::string& what, std::string& out);

/// Reads a string that must be one of `names`; index is its position in the list.
bool readEnum(ParseContext& ctx, const toml::node& node, const std::string& what,
              std::initializer_list<const char*> names, int& index);

/// Reads an array of exactly n numbers.
bool readFloats(ParseContext& ctx, const toml::node& node, const std::string& what, int n, float* out);
bool readVec3(ParseContext& ctx, const toml::node& node, const std::string& what, glm::vec3& out);
bool readVec2(ParseContext& ctx, const toml::node& node, const std::string& what, glm::vec2& out);

/// Fails with "must be > 0" unless value > 0.
bool requirePositive(ParseContext& ctx, const toml::node& node, const std::string& what, float value);

/// The table under `key` of the document, or nullptr when absent; a non-table is an error.
bool getTable(ParseContext& ctx, const toml::table& doc, const char* key, const toml::table*& out);

} // namespace toml_read
