// SPDX-License-Identifier: BSD-3-Clause
// Which joints are corrected, and with which threshold and window, as a user gives them:
// by joint name, the values as text (an empty one is the recording's own). Turned into the
// core's per-joint settings (JointSetting) for the joints at hand; every interface (the
// filter's properties, jitter-correct's options) gives its words to this one place.
#ifndef JitterJointChoices_h
#define JitterJointChoices_h

#include "JitterTypes.h"

#include <cstddef>
#include <map>
#include <string>
#include <vector>

namespace jitter
{

class JointChoices
{
public:
  struct Entry
  {
    std::string Joint;
    std::string VelocityThreshold; // m/s; empty: the recording's
    std::string Window;            // in the recording's window unit; empty: the recording's
  };

  // A joint left out passes through unchanged; every joint is corrected unless left out.
  // Whether anything changed.
  bool SetCorrected(const std::string& joint, bool corrected);
  bool IsCorrected(const std::string& joint) const;
  void CorrectEveryJoint();

  void AddParameters(const Entry& entry);
  void ClearParameters();
  const std::vector<Entry>& Parameters() const { return this->Entries; }

  // Whether every joint is corrected with the recording's parameters.
  bool Empty() const;

  // Throws jitter::Error naming the joint when a value is not a number or would not be
  // accepted as the recording's (ValidateParameters), whether or not the joint is at hand.
  void Validate(const jitter::Parameters& recording) const;

  // The settings of the joints `names`, in their order (none when Empty()). A name given
  // matches a joint exactly, or else in any letter case; names matching none of `names`
  // are left out here (UnknownNames() tells them). Validates first.
  std::vector<JointSetting> SettingsFor(
    const std::vector<std::string>& names, const jitter::Parameters& recording) const;

  // The threshold and the window joint `name` is corrected with.
  void ValuesFor(const std::string& name, const jitter::Parameters& recording, double& threshold,
    double& window) const;

  // The names given, switched off or with parameters, that match none of `names`; and
  // the message that says so, listing the joints there are.
  std::vector<std::string> UnknownNames(const std::vector<std::string>& names) const;
  static std::string UnknownNamesMessage(
    const std::vector<std::string>& unknown, const std::vector<std::string>& names);

private:
  std::map<std::string, bool> Selection;
  std::vector<Entry> Entries;
};

} // namespace jitter

#endif
