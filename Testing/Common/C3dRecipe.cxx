// SPDX-License-Identifier: BSD-3-Clause
#include "C3dRecipe.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

namespace jitter_testing
{
namespace
{

// Bytes in the processor's order, from the little-endian bytes of the value: reversed for
// MIPS; for a DEC real, the little-endian bytes of four times the value (VAX's exponent
// is biased by two more) with the two 16-bit halves swapped.
class Encoder
{
public:
  explicit Encoder(int processor)
    : Processor(processor)
  {
  }

  void Word(std::string& out, int value) const
  {
    const auto bits = static_cast<std::uint16_t>(value);
    unsigned char b[2] = { static_cast<unsigned char>(bits & 0xFF),
      static_cast<unsigned char>(bits >> 8) };
    if (this->Processor == 3)
    {
      std::swap(b[0], b[1]);
    }
    out.append(reinterpret_cast<const char*>(b), 2);
  }

  void Real(std::string& out, double value) const
  {
    float single = static_cast<float>(value);
    if (this->Processor == 2)
    {
      single *= 4.0f;
    }
    unsigned char b[4];
    std::memcpy(b, &single, 4); // the machines running the tests are little-endian
    if (this->Processor == 3)
    {
      std::reverse(b, b + 4);
    }
    if (this->Processor == 2)
    {
      std::swap(b[0], b[2]);
      std::swap(b[1], b[3]);
    }
    out.append(reinterpret_cast<const char*>(b), 4);
  }

private:
  int Processor;
};

class Records
{
public:
  explicit Records(const Encoder& encoder)
    : Numbers(encoder)
  {
  }

  void Group(int id, const std::string& name)
  {
    std::string body(1, '\0'); // no description
    this->Add(-id, name, body);
  }

  void Words(int group, const std::string& name, const std::vector<int>& values, bool scalar)
  {
    std::string body;
    body += static_cast<char>(2);
    if (scalar)
    {
      body += '\0'; // no dimensions
    }
    else
    {
      body += '\1'; // one dimension: the count
      body += static_cast<char>(values.size());
    }
    for (const int v : values)
    {
      this->Numbers.Word(body, v);
    }
    body += '\0';
    this->Add(group, name, body);
  }

  void Real(int group, const std::string& name, double value)
  {
    std::string body;
    body += static_cast<char>(4);
    body += '\0';
    this->Numbers.Real(body, value);
    body += static_cast<char>(7);
    body += "a value"; // a description, which readers skip
    this->Add(group, name, body);
  }

  void Text(int group, const std::string& name, const std::vector<std::string>& values)
  {
    std::size_t width = 1;
    for (const std::string& v : values)
    {
      width = std::max(width, v.size());
    }
    std::string body;
    body += static_cast<char>(-1);
    body += static_cast<char>(2);
    body += static_cast<char>(width);
    body += static_cast<char>(values.size());
    for (const std::string& v : values)
    {
      body += v + std::string(width - v.size(), ' ');
    }
    body += '\0';
    this->Add(group, name, body);
  }

  std::vector<std::string> List;

private:
  void Add(int id, const std::string& name, const std::string& body)
  {
    std::string record;
    record += static_cast<char>(name.size());
    record += static_cast<char>(id);
    record += name;
    this->Numbers.Word(record, static_cast<int>(body.size() + 2));
    record += body;
    this->List.push_back(record);
  }

  const Encoder& Numbers;
};

// The scale as the file has it: a 32-bit real.
double FileScale(const C3dRecipe& recipe)
{
  return static_cast<double>(static_cast<float>(recipe.Scale));
}

std::size_t PointsOf(const C3dRecipe& recipe)
{
  return recipe.Points ? recipe.Points : recipe.Labels.size();
}

std::string ParameterSection(const C3dRecipe& recipe, int dataStart)
{
  const Encoder numbers(recipe.Processor);
  Records groups(numbers);
  groups.Group(1, "POINT");
  groups.Group(2, "ANALOG");
  groups.Group(3, "TRIAL");
  Records parameters(numbers);
  const std::size_t points = PointsOf(recipe);
  parameters.Words(1, "USED", { static_cast<int>(points) }, true);
  parameters.Real(1, "SCALE", recipe.FloatStorage ? -recipe.Scale : recipe.Scale);
  parameters.Real(1, "RATE", recipe.Rate);
  parameters.Words(1, "DATA_START", { dataStart }, true);
  if (recipe.TrialFrames)
  {
    parameters.Real(1, "FRAMES", static_cast<double>(recipe.Frames));
    const std::uint32_t last = recipe.FirstFrame + static_cast<std::uint32_t>(recipe.Frames) - 1;
    parameters.Words(3, "ACTUAL_START_FIELD",
      { static_cast<int>(recipe.FirstFrame & 0xFFFF), static_cast<int>(recipe.FirstFrame >> 16) },
      false);
    parameters.Words(3, "ACTUAL_END_FIELD",
      { static_cast<int>(last & 0xFFFF), static_cast<int>(last >> 16) }, false);
  }
  else
  {
    parameters.Words(1, "FRAMES", { static_cast<int>(recipe.Frames) }, true);
  }
  for (std::size_t from = 0, n = 1; from < recipe.Labels.size(); from += 255, ++n)
  {
    const auto end =
      recipe.Labels.begin() + static_cast<long>(std::min(recipe.Labels.size(), from + 255));
    parameters.Text(1, n == 1 ? "LABELS" : "LABELS" + std::to_string(n),
      std::vector<std::string>(recipe.Labels.begin() + static_cast<long>(from), end));
  }
  if (!recipe.Units.empty())
  {
    parameters.Text(1, "UNITS", { recipe.Units });
  }
  parameters.Words(2, "USED", { static_cast<int>(recipe.AnalogChannels) }, true);
  parameters.Real(2, "RATE", recipe.Rate * static_cast<double>(recipe.AnalogSamplesPerFrame));

  std::vector<std::string> all = recipe.GroupsAfterParameters ? parameters.List : groups.List;
  const std::vector<std::string>& then =
    recipe.GroupsAfterParameters ? groups.List : parameters.List;
  all.insert(all.end(), then.begin(), then.end());
  std::string section(4, '\0');
  for (const std::string& record : all)
  {
    section += record;
  }
  section += std::string(2, '\0'); // a record with no name: the end
  const std::size_t blocks = (section.size() + 511) / 512;
  section.resize(blocks * 512, '\0');
  section[2] = static_cast<char>(blocks);
  section[3] = static_cast<char>(83 + recipe.Processor);
  return section;
}

} // namespace

std::size_t C3dDataOffset(const C3dRecipe& recipe)
{
  return 512 + ParameterSection(recipe, 0).size();
}

std::size_t C3dFrameBytes(const C3dRecipe& recipe)
{
  return (4 * PointsOf(recipe) + recipe.AnalogChannels * recipe.AnalogSamplesPerFrame) *
         (recipe.FloatStorage ? 4 : 2);
}

double StoredCoordinate(const C3dRecipe& recipe, double value)
{
  if (recipe.FloatStorage)
  {
    return static_cast<double>(static_cast<float>(value));
  }
  return static_cast<double>(std::lround(value / FileScale(recipe))) * FileScale(recipe);
}

std::string MakeC3d(const C3dRecipe& recipe)
{
  const Encoder numbers(recipe.Processor);
  const int dataStart = static_cast<int>(C3dDataOffset(recipe) / 512 + 1);
  const std::size_t points = PointsOf(recipe);
  const std::size_t analog = recipe.AnalogChannels * recipe.AnalogSamplesPerFrame;

  std::string header;
  header += static_cast<char>(2);
  header += static_cast<char>(0x50);
  numbers.Word(header, static_cast<int>(points));
  numbers.Word(header, static_cast<int>(analog));
  const std::uint32_t last = recipe.FirstFrame + static_cast<std::uint32_t>(recipe.Frames) - 1;
  numbers.Word(header, static_cast<int>(std::min<std::uint32_t>(recipe.FirstFrame, 65535)));
  numbers.Word(header, static_cast<int>(std::min<std::uint32_t>(last, 65535)));
  numbers.Word(header, 10);
  numbers.Real(header, recipe.FloatStorage ? -recipe.Scale : recipe.Scale);
  numbers.Word(header, dataStart);
  numbers.Word(header, static_cast<int>(recipe.AnalogSamplesPerFrame));
  numbers.Real(header, recipe.Rate);
  header.resize(512, '\0');

  std::string file = header + ParameterSection(recipe, dataStart);
  for (std::size_t f = 0; f < recipe.Frames; ++f)
  {
    for (std::size_t p = 0; p < points; ++p)
    {
      const C3dSample s = recipe.Sample ? recipe.Sample(f, p) : C3dSample{};
      for (const double v : { s.X, s.Y, s.Z })
      {
        if (recipe.FloatStorage)
        {
          numbers.Real(file, v);
        }
        else
        {
          numbers.Word(file, static_cast<int>(std::lround(v / FileScale(recipe))));
        }
      }
      if (recipe.FloatStorage)
      {
        numbers.Real(file, s.Residual);
      }
      else
      {
        numbers.Word(file, static_cast<int>(s.Residual));
      }
    }
    for (std::size_t a = 0; a < analog; ++a)
    {
      const double v = recipe.Analog ? recipe.Analog(f, a) : 0.0;
      if (recipe.FloatStorage)
      {
        numbers.Real(file, v);
      }
      else
      {
        numbers.Word(file, static_cast<int>(v));
      }
    }
  }
  return file + recipe.Trailer;
}

} // namespace jitter_testing
