// SPDX-License-Identifier: BSD-3-Clause
// Metadata values across formats. A recording's metadata travels as text (JointTable::
// Metadata, the field data of the pipeline), the way a .tsv holds it and the reference
// toolbox reads it back with ast.literal_eval. The structured formats (JSON, XLSX, MAT)
// hold typed values instead. This file converts between the two so that a value survives
// any trip through any format: the text of a value reads back to the same value.
#ifndef JitterMetadataValue_h
#define JitterMetadataValue_h

#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace jitter
{

// A value as the toolbox holds it in Python: None, a bool, an int, a float, a str, a list,
// or a dict with str keys in order.
struct MetadataValue
{
  enum class Kind
  {
    None,
    Bool,
    Int,
    Float,
    String,
    List,
    Dict
  };
  Kind Type = Kind::None;
  bool Boolean = false;
  std::string Integer; // an int's decimal digits with its sign: Python ints have no bound
  double Number = 0.0;
  std::string Text; // a str, UTF-8
  std::vector<MetadataValue> Items;
  std::vector<std::pair<std::string, MetadataValue>> Fields;

  static MetadataValue OfString(std::string text);
  static MetadataValue OfFloat(double value);
  static MetadataValue OfInt(long long value);
  static MetadataValue OfBool(bool value);

  bool operator==(const MetadataValue& other) const;
  bool operator!=(const MetadataValue& other) const { return !(*this == other); }
};

// The value a metadata text stands for: what literal_eval makes of it (a tuple as a list),
// `nan`, `inf` and `-inf` as floats, or else the text itself as a str.
MetadataValue MetadataValueOf(std::string_view text);

// The text of a value, which MetadataValueOf() reads back to it: a str as itself, quoted
// the way Python writes it only when it would otherwise read as something else (`'30'`,
// `'True'`); any other value as Python's repr.
std::string MetadataText(const MetadataValue& value);

// Python's repr: `'a'`, `1.5`, `[1, 'b']`, `{'k': None}`, `True`.
std::string PythonRepr(const MetadataValue& value);

// The JSON text Python's json.dumps writes: `, ` and `: ` between items, floats as repr,
// NaN and Infinity for the non-finite ones, non-ASCII characters as \u escapes.
std::string JsonText(const MetadataValue& value);

// A str as a JSON string literal, the way json.dumps writes it.
std::string JsonString(std::string_view text);

// Parses JSON text (NaN, Infinity and -Infinity accepted, as Python writes them) into a
// value: integers without a fraction or exponent as ints, other numbers as floats. Throws
// jitter::Error "<where>: not valid JSON: <what>" for malformed text.
MetadataValue ParseJsonValue(std::string_view json, const std::string& where);

} // namespace jitter

#endif
