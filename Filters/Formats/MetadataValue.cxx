// SPDX-License-Identifier: BSD-3-Clause
#include "MetadataValue.h"

#include "JitterError.h"
#include "ProcessingSteps.h" // PythonFloat
#include "TextEncoding.h"

#include <simdjson.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

namespace jitter
{
namespace
{

// The subset of Python's literal grammar that ast.literal_eval accepts, enough to tell
// whether a text reads as a literal and, for those this project can hold, which value.
class PythonLiteral
{
public:
  enum class Outcome
  {
    NotLiteral,    // literal_eval raises: the text stays a str
    Literal,       // read into Value
    Unrepresented, // a literal (bytes, complex, set) that is not a metadata value here
  };

  explicit PythonLiteral(std::string_view text)
    : Text(text)
  {
  }

  Outcome Parse(MetadataValue& value)
  {
    // literal_eval drops leading spaces and tabs; the expression may end in blanks.
    while (
      this->At < this->Text.size() && (this->Text[this->At] == ' ' || this->Text[this->At] == '\t'))
    {
      ++this->At;
    }
    if (!this->Expression(value, false))
    {
      return Outcome::NotLiteral;
    }
    this->SkipBlanks(true);
    if (this->At != this->Text.size())
    {
      return Outcome::NotLiteral;
    }
    return this->Unrepresentable ? Outcome::Unrepresented : Outcome::Literal;
  }

private:
  std::string_view Text;
  std::size_t At = 0;
  bool Unrepresentable = false;
  int Depth = 0;

  bool More() const { return this->At < this->Text.size(); }
  char Peek(std::size_t ahead = 0) const
  {
    return this->At + ahead < this->Text.size() ? this->Text[this->At + ahead] : '\0';
  }

  // Inside brackets, newlines are blanks too; at the top level only a trailing one is.
  void SkipBlanks(bool newlines)
  {
    while (this->More())
    {
      const char c = this->Peek();
      if (c == ' ' || c == '\t' || c == '\f' || ((c == '\n' || c == '\r') && newlines))
      {
        ++this->At;
      }
      else if (c == '\\' && (this->Peek(1) == '\n' || this->Peek(1) == '\r'))
      {
        this->At += 2; // an explicit line continuation
      }
      else if (c == '#')
      {
        return; // a comment makes the rest of the line nothing; rare enough to refuse
      }
      else
      {
        return;
      }
    }
  }

  static bool IsIdentifierChar(char c)
  {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' ||
           static_cast<unsigned char>(c) >= 0x80;
  }

  bool Keyword(const char* word)
  {
    const std::size_t length = std::strlen(word);
    if (this->Text.substr(this->At, length) == word && !IsIdentifierChar(this->Peek(length)))
    {
      this->At += length;
      return true;
    }
    return false;
  }

  // An expression: a signed number, a complex sum, a str, a container or a name constant.
  bool Expression(MetadataValue& value, bool nested)
  {
    if (++this->Depth > 200)
    {
      return false; // Python's own parser gives up on deeper nesting as well
    }
    const bool read = this->Term(value, nested);
    --this->Depth;
    return read;
  }

  bool Term(MetadataValue& value, bool nested)
  {
    this->SkipBlanks(nested);
    const char c = this->Peek();
    if (c == '+' || c == '-')
    {
      ++this->At;
      this->SkipBlanks(nested);
      MetadataValue number;
      bool imaginary = false;
      if (!this->Number(number, imaginary))
      {
        return false; // literal_eval signs numbers only
      }
      value = std::move(number);
      if (c == '-')
      {
        Negate(value);
      }
      return this->ComplexTail(value, imaginary, nested);
    }
    if (std::isdigit(static_cast<unsigned char>(c)) ||
        (c == '.' && std::isdigit(static_cast<unsigned char>(this->Peek(1)))))
    {
      bool imaginary = false;
      return this->Number(value, imaginary) && this->ComplexTail(value, imaginary, nested);
    }
    if (c == '[' || c == '(')
    {
      return this->Sequence(value, c == '[' ? ']' : ')');
    }
    if (c == '{')
    {
      return this->Braces(value);
    }
    if (this->Keyword("True") || this->Keyword("False"))
    {
      value = MetadataValue::OfBool(this->Text[this->At - 4] == 'T');
      return true;
    }
    if (this->Keyword("None"))
    {
      value = MetadataValue();
      return true;
    }
    return this->Strings(value, nested);
  }

  static void Negate(MetadataValue& value)
  {
    if (value.Type == MetadataValue::Kind::Int)
    {
      if (value.Integer == "0")
      {
        return;
      }
      value.Integer = value.Integer.front() == '-' ? value.Integer.substr(1) : "-" + value.Integer;
    }
    else
    {
      value.Number = -value.Number;
    }
  }

  // `1+2j`: literal_eval accepts a real number plus or minus an imaginary one.
  bool ComplexTail(MetadataValue& value, bool imaginary, bool nested)
  {
    if (imaginary)
    {
      this->Unrepresentable = true;
      return true;
    }
    const std::size_t before = this->At;
    this->SkipBlanks(nested);
    const char c = this->Peek();
    if (c == '+' || c == '-')
    {
      ++this->At;
      this->SkipBlanks(nested);
      MetadataValue other;
      bool otherImaginary = false;
      if (this->Number(other, otherImaginary) && otherImaginary)
      {
        this->Unrepresentable = true;
        return true;
      }
      return false; // `1+2` is arithmetic, which literal_eval refuses
    }
    this->At = before;
    (void)value;
    return true;
  }

  bool Digits(std::string& out, bool (*isDigit)(char))
  {
    // Digits with single underscores between them, as Python allows.
    if (!this->More() || !isDigit(this->Peek()))
    {
      return false;
    }
    while (this->More())
    {
      const char c = this->Peek();
      if (isDigit(c))
      {
        out += c;
        ++this->At;
      }
      else if (c == '_' && isDigit(this->Peek(1)))
      {
        ++this->At;
      }
      else
      {
        break;
      }
    }
    return true;
  }

  static bool Decimal(char c) { return c >= '0' && c <= '9'; }
  static bool Hex(char c) { return std::isxdigit(static_cast<unsigned char>(c)) != 0; }
  static bool Octal(char c) { return c >= '0' && c <= '7'; }
  static bool Binary(char c) { return c == '0' || c == '1'; }

  bool Number(MetadataValue& value, bool& imaginary)
  {
    imaginary = false;
    const char c0 = this->Peek();
    const char prefix = static_cast<char>(std::tolower(static_cast<unsigned char>(this->Peek(1))));
    if (c0 == '0' && (prefix == 'x' || prefix == 'o' || prefix == 'b'))
    {
      this->At += 2;
      if (this->Peek() == '_')
      {
        ++this->At;
      }
      std::string digits;
      const int base = prefix == 'x' ? 16 : (prefix == 'o' ? 8 : 2);
      if (!this->Digits(digits, base == 16 ? Hex : (base == 8 ? Octal : Binary)) ||
          IsIdentifierChar(this->Peek()))
      {
        return false;
      }
      value = IntegerInBase(digits, base);
      return true;
    }
    std::string whole;
    std::string fraction;
    std::string exponent;
    bool isFloat = false;
    if (Decimal(c0) && !this->Digits(whole, Decimal))
    {
      return false;
    }
    if (this->Peek() == '.')
    {
      ++this->At;
      isFloat = true;
      if (Decimal(this->Peek()))
      {
        this->Digits(fraction, Decimal);
      }
      if (whole.empty() && fraction.empty())
      {
        return false;
      }
    }
    if (this->Peek() == 'e' || this->Peek() == 'E')
    {
      const std::size_t mark = this->At;
      ++this->At;
      std::string sign;
      if (this->Peek() == '+' || this->Peek() == '-')
      {
        sign = this->Peek();
        ++this->At;
      }
      if (!this->Digits(exponent, Decimal))
      {
        this->At = mark;
        return false;
      }
      exponent = sign + exponent;
      isFloat = true;
    }
    if (this->Peek() == 'j' || this->Peek() == 'J')
    {
      ++this->At;
      imaginary = true;
    }
    if (IsIdentifierChar(this->Peek()))
    {
      return false; // `1abc`, `1_`
    }
    if (!isFloat && !imaginary)
    {
      // Python refuses leading zeros in a non-zero decimal int (`007`).
      if (whole.size() > 1 && whole.front() == '0' &&
          whole.find_first_not_of('0') != std::string::npos)
      {
        return false;
      }
      const std::size_t first = whole.find_first_not_of('0');
      value.Type = MetadataValue::Kind::Int;
      value.Integer = first == std::string::npos ? "0" : whole.substr(first);
      return true;
    }
    const std::string text = (whole.empty() ? "0" : whole) + "." +
                             (fraction.empty() ? "0" : fraction) + "e" +
                             (exponent.empty() ? "0" : exponent);
    value = MetadataValue::OfFloat(std::strtod(text.c_str(), nullptr));
    return true;
  }

  // The decimal digits of a hexadecimal, octal or binary int, of any length.
  static MetadataValue IntegerInBase(const std::string& digits, int base)
  {
    std::vector<int> decimal{ 0 }; // least significant first
    for (char c : digits)
    {
      int carry = std::isdigit(static_cast<unsigned char>(c))
                    ? c - '0'
                    : std::tolower(static_cast<unsigned char>(c)) - 'a' + 10;
      for (int& d : decimal)
      {
        const int product = d * base + carry;
        d = product % 10;
        carry = product / 10;
      }
      while (carry > 0)
      {
        decimal.push_back(carry % 10);
        carry /= 10;
      }
    }
    while (decimal.size() > 1 && decimal.back() == 0)
    {
      decimal.pop_back();
    }
    MetadataValue value;
    value.Type = MetadataValue::Kind::Int;
    for (auto d = decimal.rbegin(); d != decimal.rend(); ++d)
    {
      value.Integer += static_cast<char>('0' + *d);
    }
    return value;
  }

  // One or more adjacent string literals, concatenated as Python does.
  bool Strings(MetadataValue& value, bool nested)
  {
    std::string joined;
    bool any = false;
    bool bytes = false;
    bool text = false;
    for (;;)
    {
      const std::size_t mark = this->At;
      bool raw = false;
      bool isBytes = false;
      // Prefixes: r, u, b, br, rb in any case; f-strings are not literals.
      std::size_t p = 0;
      while (p < 2 && std::isalpha(static_cast<unsigned char>(this->Peek(p))))
      {
        const char letter =
          static_cast<char>(std::tolower(static_cast<unsigned char>(this->Peek(p))));
        if (letter == 'r')
        {
          raw = true;
        }
        else if (letter == 'b')
        {
          isBytes = true;
        }
        else if (letter != 'u' || p > 0)
        {
          break;
        }
        ++p;
      }
      const char quote = this->Peek(p);
      if (quote != '\'' && quote != '"')
      {
        this->At = mark;
        break;
      }
      this->At += p;
      if (!this->StringBody(joined, raw))
      {
        return false;
      }
      (isBytes ? bytes : text) = true;
      any = true;
      const std::size_t after = this->At;
      this->SkipBlanks(nested);
      const char next = this->Peek();
      if (next != '\'' && next != '"' && !std::isalpha(static_cast<unsigned char>(next)))
      {
        this->At = after;
        break;
      }
    }
    if (!any || (bytes && text))
    {
      return false; // bytes and str cannot be concatenated
    }
    if (bytes)
    {
      this->Unrepresentable = true;
    }
    value = MetadataValue::OfString(std::move(joined));
    return true;
  }

  bool HexEscape(std::string& out, std::size_t digits)
  {
    std::uint32_t code = 0;
    for (std::size_t i = 0; i < digits; ++i)
    {
      const char c = this->Peek();
      if (!Hex(c))
      {
        return false;
      }
      code = code * 16 +
             static_cast<std::uint32_t>(std::isdigit(static_cast<unsigned char>(c))
                                          ? c - '0'
                                          : std::tolower(static_cast<unsigned char>(c)) - 'a' + 10);
      ++this->At;
    }
    if (code > 0x10FFFF)
    {
      return false;
    }
    detail::AppendUtf8(out, code);
    return true;
  }

  bool StringBody(std::string& out, bool raw)
  {
    const char quote = this->Peek();
    const bool triple = this->Peek(1) == quote && this->Peek(2) == quote;
    this->At += triple ? 3 : 1;
    for (;;)
    {
      if (!this->More())
      {
        return false;
      }
      const char c = this->Peek();
      if (c == quote && (!triple || (this->Peek(1) == quote && this->Peek(2) == quote)))
      {
        this->At += triple ? 3 : 1;
        return true;
      }
      if ((c == '\n' || c == '\r') && !triple)
      {
        return false;
      }
      ++this->At;
      if (c != '\\')
      {
        out += c;
        continue;
      }
      if (!this->More())
      {
        return false;
      }
      const char e = this->Peek();
      if (raw)
      {
        out += '\\';
        out += e;
        ++this->At;
        continue;
      }
      ++this->At;
      switch (e)
      {
        case '\n':
          break;
        case '\\':
        case '\'':
        case '"':
          out += e;
          break;
        case 'n':
          out += '\n';
          break;
        case 't':
          out += '\t';
          break;
        case 'r':
          out += '\r';
          break;
        case 'a':
          out += '\a';
          break;
        case 'b':
          out += '\b';
          break;
        case 'f':
          out += '\f';
          break;
        case 'v':
          out += '\v';
          break;
        case 'x':
          if (!this->HexEscape(out, 2))
          {
            return false;
          }
          break;
        case 'u':
          if (!this->HexEscape(out, 4))
          {
            return false;
          }
          break;
        case 'U':
          if (!this->HexEscape(out, 8))
          {
            return false;
          }
          break;
        case 'N':
          this->Unrepresentable = true; // a character by name: real, but not decoded here
          while (this->More() && this->Peek() != '}')
          {
            ++this->At;
          }
          ++this->At;
          break;
        default:
          if (Octal(e))
          {
            std::uint32_t code = static_cast<std::uint32_t>(e - '0');
            for (int i = 0; i < 2 && Octal(this->Peek()); ++i)
            {
              code = code * 8 + static_cast<std::uint32_t>(this->Peek() - '0');
              ++this->At;
            }
            detail::AppendUtf8(out, code);
          }
          else
          {
            out += '\\'; // an unknown escape stays as written
            out += e;
          }
      }
    }
  }

  // [a, b], (a, b) — a list or a tuple, both held as lists — and (a) a parenthesised value.
  bool Sequence(MetadataValue& value, char close)
  {
    ++this->At;
    MetadataValue list;
    list.Type = MetadataValue::Kind::List;
    bool comma = false;
    for (;;)
    {
      this->SkipBlanks(true);
      if (this->Peek() == close)
      {
        ++this->At;
        break;
      }
      if (!list.Items.empty() && !comma)
      {
        return false;
      }
      MetadataValue item;
      if (!this->Expression(item, true))
      {
        return false;
      }
      list.Items.push_back(std::move(item));
      this->SkipBlanks(true);
      comma = this->Peek() == ',';
      if (comma)
      {
        ++this->At;
      }
      else if (this->Peek() != close)
      {
        return false;
      }
    }
    if (close == ')' && list.Items.size() == 1 && !comma)
    {
      value = std::move(list.Items.front()); // (a) is a itself
      return true;
    }
    value = std::move(list);
    return true;
  }

  // {k: v, ...} a dict, {a, b} a set (a literal with no place here), {} an empty dict.
  bool Braces(MetadataValue& value)
  {
    ++this->At;
    MetadataValue dict;
    dict.Type = MetadataValue::Kind::Dict;
    bool isSet = false;
    bool first = true;
    for (;;)
    {
      this->SkipBlanks(true);
      if (this->Peek() == '}')
      {
        ++this->At;
        break;
      }
      MetadataValue key;
      if (!this->Expression(key, true))
      {
        return false;
      }
      this->SkipBlanks(true);
      if (first)
      {
        isSet = this->Peek() != ':';
        first = false;
      }
      if (!isSet)
      {
        if (this->Peek() != ':')
        {
          return false;
        }
        ++this->At;
        MetadataValue item;
        if (!this->Expression(item, true))
        {
          return false;
        }
        if (key.Type != MetadataValue::Kind::String)
        {
          this->Unrepresentable = true; // a dict with keys other than str
        }
        dict.Fields.emplace_back(std::move(key.Text), std::move(item));
        this->SkipBlanks(true);
      }
      if (this->Peek() == ',')
      {
        ++this->At;
      }
      else if (this->Peek() != '}')
      {
        return false;
      }
    }
    if (isSet)
    {
      this->Unrepresentable = true;
    }
    value = std::move(dict);
    return true;
  }
};

void AppendPythonString(std::string& out, std::string_view text)
{
  // Python's repr picks single quotes unless the text has one and no double quote.
  const bool hasSingle = text.find('\'') != std::string_view::npos;
  const bool hasDouble = text.find('"') != std::string_view::npos;
  const char quote = hasSingle && !hasDouble ? '"' : '\'';
  out += quote;
  static const char* hex = "0123456789abcdef";
  for (char c : text)
  {
    const auto byte = static_cast<unsigned char>(c);
    if (c == quote || c == '\\')
    {
      out += '\\';
      out += c;
    }
    else if (c == '\n')
    {
      out += "\\n";
    }
    else if (c == '\r')
    {
      out += "\\r";
    }
    else if (c == '\t')
    {
      out += "\\t";
    }
    else if (byte < 0x20 || byte == 0x7f)
    {
      out += "\\x";
      out += hex[byte >> 4];
      out += hex[byte & 15];
    }
    else
    {
      out += c; // UTF-8 passes through, as Python's repr keeps printable characters
    }
  }
  out += quote;
}

std::string FloatRepr(double value)
{
  if (std::isnan(value))
  {
    return "nan";
  }
  if (std::isinf(value))
  {
    return value > 0 ? "inf" : "-inf";
  }
  return PythonFloat(value);
}

void AppendJsonString(std::string& out, std::string_view text)
{
  static const char* hex = "0123456789abcdef";
  auto unicode = [&](std::uint32_t unit)
  {
    out += "\\u";
    for (int shift = 12; shift >= 0; shift -= 4)
    {
      out += hex[(unit >> shift) & 15];
    }
  };
  out += '"';
  for (std::size_t i = 0; i < text.size(); ++i)
  {
    const auto byte = static_cast<unsigned char>(text[i]);
    if (byte < 0x80)
    {
      switch (byte)
      {
        case '"':
          out += "\\\"";
          break;
        case '\\':
          out += "\\\\";
          break;
        case '\n':
          out += "\\n";
          break;
        case '\r':
          out += "\\r";
          break;
        case '\t':
          out += "\\t";
          break;
        case '\b':
          out += "\\b";
          break;
        case '\f':
          out += "\\f";
          break;
        default:
          if (byte < 0x20 || byte == 0x7f)
          {
            unicode(byte);
          }
          else
          {
            out += static_cast<char>(byte);
          }
      }
      continue;
    }
    // Decode one UTF-8 sequence; json.dumps escapes every non-ASCII character.
    std::uint32_t code = 0xFFFD;
    std::size_t length = byte >= 0xF0 ? 4 : (byte >= 0xE0 ? 3 : (byte >= 0xC0 ? 2 : 1));
    if (length > 1 && i + length <= text.size())
    {
      code = byte & (0x7F >> length);
      for (std::size_t k = 1; k < length; ++k)
      {
        code = (code << 6) | (static_cast<unsigned char>(text[i + k]) & 0x3F);
      }
      i += length - 1;
    }
    if (code >= 0x10000)
    {
      code -= 0x10000;
      unicode(0xD800 + (code >> 10));
      unicode(0xDC00 + (code & 0x3FF));
    }
    else
    {
      unicode(code);
    }
  }
  out += '"';
}

std::string FloatJson(double value)
{
  if (std::isnan(value))
  {
    return "NaN";
  }
  if (std::isinf(value))
  {
    return value > 0 ? "Infinity" : "-Infinity";
  }
  return PythonFloat(value);
}

// How a value is spelt: as Python's repr, or as json.dumps writes it.
struct Spelling
{
  const char* True;
  const char* False;
  const char* None;
  void (*String)(std::string& out, std::string_view text);
  std::string (*Float)(double value);
};
const Spelling Python = { "True", "False", "None", &AppendPythonString, &FloatRepr };
const Spelling Json = { "true", "false", "null", &AppendJsonString, &FloatJson };

void AppendValue(std::string& out, const MetadataValue& value, const Spelling& spelling)
{
  using Kind = MetadataValue::Kind;
  switch (value.Type)
  {
    case Kind::None:
      out += spelling.None;
      break;
    case Kind::Bool:
      out += value.Boolean ? spelling.True : spelling.False;
      break;
    case Kind::Int:
      out += value.Integer;
      break;
    case Kind::Float:
      out += spelling.Float(value.Number);
      break;
    case Kind::String:
      spelling.String(out, value.Text);
      break;
    case Kind::List:
      out += '[';
      for (std::size_t i = 0; i < value.Items.size(); ++i)
      {
        out += i ? ", " : "";
        AppendValue(out, value.Items[i], spelling);
      }
      out += ']';
      break;
    case Kind::Dict:
      out += '{';
      for (std::size_t i = 0; i < value.Fields.size(); ++i)
      {
        out += i ? ", " : "";
        spelling.String(out, value.Fields[i].first);
        out += ": ";
        AppendValue(out, value.Fields[i].second, spelling);
      }
      out += '}';
      break;
  }
}

} // namespace

MetadataValue MetadataValue::OfString(std::string text)
{
  MetadataValue value;
  value.Type = Kind::String;
  value.Text = std::move(text);
  return value;
}

MetadataValue MetadataValue::OfFloat(double number)
{
  MetadataValue value;
  value.Type = Kind::Float;
  value.Number = number;
  return value;
}

MetadataValue MetadataValue::OfInt(long long number)
{
  MetadataValue value;
  value.Type = Kind::Int;
  value.Integer = std::to_string(number);
  return value;
}

MetadataValue MetadataValue::OfBool(bool flag)
{
  MetadataValue value;
  value.Type = Kind::Bool;
  value.Boolean = flag;
  return value;
}

bool MetadataValue::operator==(const MetadataValue& other) const
{
  if (this->Type != other.Type)
  {
    return false;
  }
  switch (this->Type)
  {
    case Kind::None:
      return true;
    case Kind::Bool:
      return this->Boolean == other.Boolean;
    case Kind::Int:
      return this->Integer == other.Integer;
    case Kind::Float:
      // Bit for bit, so that NaN equals NaN and 0.0 differs from -0.0.
      return std::memcmp(&this->Number, &other.Number, sizeof(double)) == 0 ||
             (std::isnan(this->Number) && std::isnan(other.Number));
    case Kind::String:
      return this->Text == other.Text;
    case Kind::List:
      return this->Items == other.Items;
    case Kind::Dict:
      return this->Fields == other.Fields;
  }
  return false;
}

MetadataValue MetadataValueOf(std::string_view text)
{
  if (text == "nan" || text == "inf" || text == "-inf")
  {
    // What repr writes of the non-finite floats, which literal_eval cannot read back.
    return MetadataValue::OfFloat(text == "nan"
                                    ? std::numeric_limits<double>::quiet_NaN()
                                    : (text == "inf" ? std::numeric_limits<double>::infinity()
                                                     : -std::numeric_limits<double>::infinity()));
  }
  MetadataValue value;
  if (PythonLiteral(text).Parse(value) == PythonLiteral::Outcome::Literal)
  {
    return value;
  }
  return MetadataValue::OfString(std::string(text));
}

std::string MetadataText(const MetadataValue& value)
{
  if (value.Type == MetadataValue::Kind::String)
  {
    // Bare unless some reading would take it for another value; a text a table cannot
    // hold on one line (a line break, a leading blank) is quoted too.
    MetadataValue read;
    const std::string_view text = value.Text;
    const bool literal = PythonLiteral(text).Parse(read) != PythonLiteral::Outcome::NotLiteral;
    const bool special = text == "nan" || text == "inf" || text == "-inf";
    const bool awkward = text.find_first_of("\n\r") != std::string_view::npos ||
                         (!text.empty() && (text.front() == ' ' || text.front() == '\t' ||
                                             text.back() == ' ' || text.back() == '\t'));
    if (!literal && !special && !awkward)
    {
      return value.Text;
    }
  }
  return PythonRepr(value);
}

std::string PythonRepr(const MetadataValue& value)
{
  std::string out;
  AppendValue(out, value, Python);
  return out;
}

std::string JsonText(const MetadataValue& value)
{
  std::string out;
  AppendValue(out, value, Json);
  return out;
}

std::string JsonString(std::string_view text)
{
  std::string out;
  AppendJsonString(out, text);
  return out;
}

namespace
{

MetadataValue FromJson(simdjson::dom::element element)
{
  using simdjson::dom::element_type;
  switch (element.type())
  {
    case element_type::ARRAY:
    {
      MetadataValue list;
      list.Type = MetadataValue::Kind::List;
      for (simdjson::dom::element item : element.get_array())
      {
        list.Items.push_back(FromJson(item));
      }
      return list;
    }
    case element_type::OBJECT:
    {
      MetadataValue dict;
      dict.Type = MetadataValue::Kind::Dict;
      for (simdjson::dom::key_value_pair field : element.get_object())
      {
        dict.Fields.emplace_back(std::string(field.key), FromJson(field.value));
      }
      return dict;
    }
    case element_type::INT64:
      return MetadataValue::OfInt(element.get_int64().value());
    case element_type::UINT64:
    {
      MetadataValue value;
      value.Type = MetadataValue::Kind::Int;
      value.Integer = std::to_string(element.get_uint64().value());
      return value;
    }
    case element_type::DOUBLE:
      return MetadataValue::OfFloat(element.get_double().value());
    case element_type::STRING:
      return MetadataValue::OfString(std::string(element.get_string().value()));
    case element_type::BOOL:
      return MetadataValue::OfBool(element.get_bool().value());
    case element_type::NULL_VALUE:
      return MetadataValue();
  }
  return MetadataValue();
}

} // namespace

MetadataValue ParseJsonValue(std::string_view json, const std::string& where)
{
  // Python writes the non-finite floats as bare words that JSON lacks: read them as
  // markers, strings the real text cannot hold, then put the floats back.
  std::string text;
  text.reserve(json.size() + 16);
  bool inString = false;
  bool sawSpecial = false;
  for (std::size_t i = 0; i < json.size(); ++i)
  {
    const char c = json[i];
    if (inString)
    {
      text += c;
      if (c == '\\' && i + 1 < json.size())
      {
        text += json[++i];
      }
      else if (c == '"')
      {
        inString = false;
      }
      continue;
    }
    if (c == '"')
    {
      inString = true;
    }
    const std::string_view rest = json.substr(i);
    if (rest.substr(0, 3) == "NaN")
    {
      text += "\"\\u0000nan\"";
      i += 2;
      sawSpecial = true;
    }
    else if (rest.substr(0, 8) == "Infinity")
    {
      text += "\"\\u0000inf\"";
      i += 7;
      sawSpecial = true;
    }
    else if (rest.substr(0, 9) == "-Infinity")
    {
      text += "\"\\u0000-inf\"";
      i += 8;
      sawSpecial = true;
    }
    else
    {
      text += c;
    }
  }
  simdjson::dom::parser parser;
  simdjson::padded_string padded(text);
  simdjson::dom::element root;
  const auto error = parser.parse(padded).get(root);
  if (error)
  {
    throw Error(where + ": not valid JSON: " + simdjson::error_message(error));
  }
  MetadataValue value = FromJson(root);
  if (sawSpecial)
  {
    struct Restore
    {
      static void Walk(MetadataValue& v)
      {
        if (v.Type == MetadataValue::Kind::String && !v.Text.empty() && v.Text.front() == '\0')
        {
          const std::string word = v.Text.substr(1);
          v = MetadataValue::OfFloat(word == "nan"   ? std::numeric_limits<double>::quiet_NaN()
                                     : word == "inf" ? std::numeric_limits<double>::infinity()
                                                     : -std::numeric_limits<double>::infinity());
        }
        for (auto& item : v.Items)
        {
          Walk(item);
        }
        for (auto& field : v.Fields)
        {
          Walk(field.second);
        }
      }
    };
    Restore::Walk(value);
  }
  return value;
}

} // namespace jitter
