// SPDX-License-Identifier: BSD-3-Clause
#include "JointChoices.h"

#include "JitterError.h"
#include "ParameterChecks.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <limits>

namespace jitter
{
namespace
{

std::string Lower(const std::string& text)
{
  std::string lower = text;
  for (char& c : lower)
  {
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  return lower;
}

// The joint of `names` that `given` means: the same name, else the same in any case; the
// number of names when there is none.
std::size_t Match(const std::string& given, const std::vector<std::string>& names)
{
  const auto exact = std::find(names.begin(), names.end(), given);
  if (exact != names.end())
  {
    return static_cast<std::size_t>(exact - names.begin());
  }
  const std::string lower = Lower(given);
  for (std::size_t j = 0; j < names.size(); ++j)
  {
    if (Lower(names[j]) == lower)
    {
      return j;
    }
  }
  return names.size();
}

// A value as text: empty for the recording's own (NaN); else the whole text a number.
double ValueOf(const std::string& text, const std::string& joint, const char* what)
{
  if (text.empty())
  {
    return std::numeric_limits<double>::quiet_NaN();
  }
  const char* start = text.c_str();
  char* end = nullptr;
  errno = 0;
  const double value = std::strtod(start, &end);
  if (end == start || *end != '\0' || errno == ERANGE || !std::isfinite(value))
  {
    throw Error("joint '" + joint + "': the " + what + " '" + text + "' is not a number");
  }
  return value;
}

} // namespace

bool JointChoices::SetCorrected(const std::string& joint, bool corrected)
{
  const auto found = this->Selection.find(joint);
  if (found != this->Selection.end() && found->second == corrected)
  {
    return false;
  }
  this->Selection[joint] = corrected;
  return true;
}

bool JointChoices::IsCorrected(const std::string& joint) const
{
  const auto found = this->Selection.find(joint);
  return found == this->Selection.end() || found->second;
}

void JointChoices::CorrectEveryJoint()
{
  this->Selection.clear();
}

void JointChoices::AddParameters(const Entry& entry)
{
  this->Entries.push_back(entry);
}

void JointChoices::ClearParameters()
{
  this->Entries.clear();
}

bool JointChoices::Empty() const
{
  return this->Entries.empty() && std::all_of(this->Selection.begin(), this->Selection.end(),
                                    [](const auto& entry) { return entry.second; });
}

void JointChoices::Validate(const jitter::Parameters& recording) const
{
  for (const Entry& entry : this->Entries)
  {
    jitter::Parameters own = recording;
    const double threshold = ValueOf(entry.VelocityThreshold, entry.Joint, "velocity threshold");
    const double window = ValueOf(entry.Window, entry.Joint, "window");
    own.VelocityThreshold = std::isnan(threshold) ? recording.VelocityThreshold : threshold;
    own.Window = std::isnan(window) ? recording.Window : window;
    const std::string why = ValidateParameters(own);
    if (!why.empty())
    {
      throw Error("joint '" + entry.Joint + "': " + why);
    }
  }
}

std::vector<JointSetting> JointChoices::SettingsFor(
  const std::vector<std::string>& names, const jitter::Parameters& recording) const
{
  this->Validate(recording);
  if (this->Empty())
  {
    return {};
  }
  std::vector<JointSetting> settings(names.size());
  for (const auto& [joint, corrected] : this->Selection)
  {
    const std::size_t j = Match(joint, names);
    if (j < names.size())
    {
      settings[j].Corrected = corrected;
    }
  }
  // A joint given twice takes its later values, as a later option overrides an earlier one.
  for (const Entry& entry : this->Entries)
  {
    const std::size_t j = Match(entry.Joint, names);
    if (j < names.size())
    {
      const double threshold = ValueOf(entry.VelocityThreshold, entry.Joint, "velocity threshold");
      const double window = ValueOf(entry.Window, entry.Joint, "window");
      settings[j].VelocityThreshold =
        std::isnan(threshold) ? settings[j].VelocityThreshold : threshold;
      settings[j].Window = std::isnan(window) ? settings[j].Window : window;
    }
  }
  return settings;
}

void JointChoices::ValuesFor(const std::string& name, const jitter::Parameters& recording,
  double& threshold, double& window) const
{
  threshold = recording.VelocityThreshold;
  window = recording.Window;
  const std::vector<std::string> one{ name };
  for (const Entry& entry : this->Entries)
  {
    if (Match(entry.Joint, one) == 0)
    {
      const double t = ValueOf(entry.VelocityThreshold, entry.Joint, "velocity threshold");
      const double w = ValueOf(entry.Window, entry.Joint, "window");
      threshold = std::isnan(t) ? threshold : t;
      window = std::isnan(w) ? window : w;
    }
  }
}

std::vector<std::string> JointChoices::UnknownNames(const std::vector<std::string>& names) const
{
  std::vector<std::string> unknown;
  auto check = [&](const std::string& joint)
  {
    if (Match(joint, names) == names.size() &&
        std::find(unknown.begin(), unknown.end(), joint) == unknown.end())
    {
      unknown.push_back(joint);
    }
  };
  // A joint said to be corrected is what every joint is: only one switched off matters
  // (a selection kept from another recording must not stop this one).
  for (const auto& entry : this->Selection)
  {
    if (!entry.second)
    {
      check(entry.first);
    }
  }
  for (const Entry& entry : this->Entries)
  {
    check(entry.Joint);
  }
  return unknown;
}

std::string JointChoices::UnknownNamesMessage(
  const std::vector<std::string>& unknown, const std::vector<std::string>& names)
{
  std::string message =
    unknown.size() == 1 ? "no joint named '" + unknown[0] + "' in the input" : "no joints named";
  if (unknown.size() > 1)
  {
    for (std::size_t i = 0; i < unknown.size(); ++i)
    {
      message += (i == 0 ? " '" : ", '") + unknown[i] + "'";
    }
    message += " in the input";
  }
  message += " (its joints: ";
  for (std::size_t j = 0; j < names.size(); ++j)
  {
    message += (j == 0 ? "" : ", ") + names[j];
  }
  return message + ")";
}

} // namespace jitter
