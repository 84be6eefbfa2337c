// SPDX-License-Identifier: BSD-3-Clause
// The command line of jitter-correct, parsed without any VTK so it can be tested alone.
#ifndef JitterCorrectOptions_h
#define JitterCorrectOptions_h

#include <string>
#include <vector>

struct JitterCorrectOptions
{
  std::string Input;
  std::string Output;
  double Threshold = 1.0;
  double Window = 5.0;
  int WindowUnit = 0; // vtkJitterCorrectionFilter::WindowUnits
  int Method = 0;     // vtkJitterCorrectionFilter::InterpolationMethods
  int LengthUnit = 0; // vtkJitterCorrectionFilter::LengthUnits
  int TimeUnit = 0;   // vtkJointSequenceReader::TimeUnits
  bool CorrectTwitches = true;
  bool CorrectJumps = true;
  bool ZerosMissing = false;
  // Per joint, by name: only these corrected (--joints; none: every joint), and their own
  // threshold or window (--joint-threshold, --joint-window: NAME, then the value as given).
  std::vector<std::string> Joints;
  std::vector<std::vector<std::string>> JointValues; // {name, threshold, window}
  std::string JointParametersFile;                   // --joint-parameters
  std::string SpeedPercentiles; // --speed-percentiles: where the table goes ("-": stdout)
  bool Quiet = false;
  // --progress: report progress on stderr from the start, terminal or not (by default: only
  // on a terminal, once the work has taken a second).
  bool Progress = false;
  bool Help = false;
  bool Version = false;
};

// Fills `options` from the arguments (without the program name). Returns an empty string
// on success, otherwise what is wrong with the command line.
std::string ParseJitterCorrectOptions(
  const std::vector<std::string>& arguments, JitterCorrectOptions& options);

// The --help text.
std::string JitterCorrectUsage();

#endif
