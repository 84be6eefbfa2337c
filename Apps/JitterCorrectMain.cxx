// SPDX-License-Identifier: BSD-3-Clause
// jitter-correct INPUT OUTPUT [options]: reader -> filter -> writer, the same classes the
// ParaView plugin uses, in a plain VTK pipeline.
#include "AtomicFile.h"
#include "HeapPages.h"
#include "JitterCorrectOptions.h"
#include "JitterError.h"
#include "JointChoices.h"
#include "JointParametersFile.h"
#include "ProgressLine.h"
#include "SmpThreads.h"
#include "SpeedPercentilesText.h"

#include "vtkCommand.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkJitterCorrectionFilter.h"
#include "vtkJointArrays.h"
#include "vtkJointSequenceReader.h"
#include "vtkJointSequenceWriter.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkTable.h"

#include <algorithm>
#include <cctype>
#include <climits>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <string>
#include <sys/stat.h>
#include <unistd.h>
#include <vector>

#if defined(__has_include)
#if __has_include(<valgrind/valgrind.h>)
#include <valgrind/valgrind.h>
#define JITTER_UNDER_VALGRIND() (RUNNING_ON_VALGRIND != 0)
#endif
#endif
#ifndef JITTER_UNDER_VALGRIND
#define JITTER_UNDER_VALGRIND() false
#endif

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define JITTER_SANITIZED 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) ||                         \
  __has_feature(memory_sanitizer) || __has_feature(leak_sanitizer)
#define JITTER_SANITIZED 1
#endif
#endif
#ifndef JITTER_SANITIZED
#define JITTER_SANITIZED 0
#endif

namespace
{

// The end of a run that succeeded, its output in place and its text printed: the process
// ends without destroying the pipeline, VTK's objects and the kept threads one by one, and
// the system takes back its memory at once (3-4 ms of the 50 ms the 1-minute recording
// takes). A build with a sanitizer, and a run under valgrind, tear everything down as
// usual, so that their leak checks still see every object freed.
int EndOfSuccessfulRun()
{
  std::cout.flush();
  if (std::fflush(stdout) != 0 || std::ferror(stdout) || !std::cout)
  {
    std::cerr << "error: the standard output could not be written (the output file is "
                 "complete)\n";
    return 1;
  }
  if (JITTER_SANITIZED || JITTER_UNDER_VALGRIND())
  {
    return 0;
  }
  std::cerr.flush();
  std::fflush(nullptr);
  std::_Exit(0);
}

// Collects what the pipeline reports instead of letting VTK print it with its own
// decorations: the user sees "error: <message>" and nothing else.
class Messages : public vtkCommand
{
public:
  static Messages* New() { return new Messages; }
  void Execute(vtkObject*, unsigned long event, void* data) override
  {
    std::string text = data ? static_cast<const char*>(data) : "";
    // vtkErrorMacro text starts with "ERROR: In <file>, line N\n<class> (<address>): ".
    const std::size_t separator = text.find("): ");
    if (separator != std::string::npos)
    {
      text = text.substr(separator + 3);
    }
    while (!text.empty() && (text.back() == '\n' || text.back() == ' '))
    {
      text.pop_back();
    }
    std::vector<std::string>& kept =
      event == vtkCommand::ErrorEvent ? this->Errors : this->Warnings;
    // The pipeline runs the filter once to check the parameters and once to write: what it
    // says twice is said once.
    if (std::find(kept.begin(), kept.end(), text) == kept.end())
    {
      kept.push_back(text);
    }
  }
  std::vector<std::string> Errors;
  std::vector<std::string> Warnings;
};

// A recording of a single pose passes through the filter as it is, without totals: nothing
// was corrected.
long long Total(vtkPolyData* data, const char* name)
{
  auto* array = vtkIdTypeArray::SafeDownCast(data->GetFieldData()->GetArray(name));
  return array ? static_cast<long long>(array->GetValue(0)) : 0;
}

// The same file under two names (or a link) would be replaced by its own correction.
bool SameFile(const std::string& a, const std::string& b)
{
  struct stat first;
  struct stat second;
  return ::stat(a.c_str(), &first) == 0 && ::stat(b.c_str(), &second) == 0 &&
         first.st_dev == second.st_dev && first.st_ino == second.st_ino;
}

int Fail(const std::vector<std::string>& errors)
{
  for (const auto& error : errors)
  {
    std::cerr << "error: " << error << "\n";
  }
  return 1;
}

} // namespace

// Same name, or the same in any letter case, as the filter matches joints.
bool SameJoint(const std::string& a, const std::string& b)
{
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(),
                                   [](char x, char y)
                                   {
                                     return std::tolower(static_cast<unsigned char>(x)) ==
                                            std::tolower(static_cast<unsigned char>(y));
                                   });
}

// --joints, --joint-threshold, --joint-window and --joint-parameters given to the filter;
// what is wrong with the parameters file, if anything.
std::string ChooseJoints(const JitterCorrectOptions& options, vtkJointSequenceReader* reader,
  vtkJitterCorrectionFilter* filter)
{
  std::vector<std::vector<std::string>> values;
  if (!options.JointParametersFile.empty())
  {
    try
    {
      values = ReadJointParametersFile(options.JointParametersFile);
    }
    catch (const jitter::Error& error)
    {
      return error.what();
    }
  }
  // The options after the file: a later value wins.
  values.insert(values.end(), options.JointValues.begin(), options.JointValues.end());
  for (const std::vector<std::string>& v : values)
  {
    filter->AddJointParameters(v[0].c_str(), v[1].c_str(), v[2].c_str());
  }
  if (options.Joints.empty())
  {
    return std::string();
  }
  std::vector<std::string> names;
  for (vtkIdType j = 0; j < reader->GetNumberOfJoints(); ++j)
  {
    names.emplace_back(reader->GetJointName(j));
  }
  std::vector<std::string> unknown;
  for (const std::string& given : options.Joints)
  {
    if (std::none_of(names.begin(), names.end(),
          [&given](const std::string& name) { return SameJoint(given, name); }))
    {
      unknown.push_back(given);
    }
  }
  if (!unknown.empty())
  {
    return "Joint selection or parameters: " +
           jitter::JointChoices::UnknownNamesMessage(unknown, names);
  }
  for (const std::string& name : names)
  {
    const bool chosen = std::any_of(options.Joints.begin(), options.Joints.end(),
      [&name](const std::string& given) { return SameJoint(given, name); });
    filter->SetJointStatus(name.c_str(), chosen ? 1 : 0);
  }
  return std::string();
}

int main(int argc, char* argv[])
{
  // The tool owns its process: the pipeline's buffers of a few megabytes come from a heap in
  // huge pages rather than each from fresh 4 KB pages (HeapPages.h).
  jitter::UseHugePagesForTheHeap();
  JitterCorrectOptions options;
  const std::string why =
    ParseJitterCorrectOptions(std::vector<std::string>(argv + 1, argv + argc), options);
  if (!why.empty())
  {
    std::cerr << "error: " << why << "\n";
    return 2;
  }
  if (options.Help)
  {
    std::cout << JitterCorrectUsage();
    return 0;
  }
  if (options.Version)
  {
    std::cout << "jitter-correct " << JITTER_VERSION << "\n";
    return 0;
  }
  if (SameFile(options.Input, options.Output))
  {
    return Fail({ options.Output + ": is the input file; write the correction to another file" });
  }

  // Joints are corrected in parallel when the SMP backend has threads; the tool owns its
  // process, so it picks the thread backend unless told otherwise.
  if (!std::getenv("VTK_SMP_BACKEND_IN_USE") && vtkSMPTools::SetBackend("STDThread"))
  {
    // Told how many, VTK does not ask the system for the number of cores again (a file
    // read, 6 us) at each of the hundreds of rounds of work a large recording takes.
    vtkSMPTools::Initialize(jitter::SmpThreadsScope::ThreadsOfThisProcess());
  }

  vtkNew<Messages> messages;
  vtkNew<vtkJointSequenceReader> reader;
  vtkNew<vtkJitterCorrectionFilter> filter;
  vtkNew<vtkJointSequenceWriter> writer;
  // Progress on stderr: on a terminal once the work takes a while, or when asked for; never
  // with --quiet.
  vtkNew<ProgressLine> progress;
  const bool terminal = ::isatty(STDERR_FILENO) == 1;
  const bool showProgress = !options.Quiet && (options.Progress || terminal);
  if (showProgress)
  {
    progress->Start(&std::cerr, terminal, options.Progress);
  }
  for (vtkObject* object : { static_cast<vtkObject*>(reader), static_cast<vtkObject*>(filter),
         static_cast<vtkObject*>(writer) })
  {
    object->AddObserver(vtkCommand::ErrorEvent, messages);
    object->AddObserver(vtkCommand::WarningEvent, messages);
    if (showProgress)
    {
      object->AddObserver(vtkCommand::ProgressEvent, progress);
    }
  }
  auto fail = [&](const std::vector<std::string>& errors)
  {
    progress->Finish(); // the line wiped before the errors
    // What was found before the error may explain it (a header count that disagrees).
    for (const auto& warning : options.Quiet ? std::vector<std::string>() : messages->Warnings)
    {
      std::cerr << "warning: " << warning << "\n";
    }
    return Fail(errors);
  };

  reader->SetFileName(options.Input.c_str());
  reader->SetTimeUnit(options.TimeUnit);
  // The read recording is for the filter alone: it takes it and corrects it where it is,
  // rather than keeping a copy beside the reader's.
  reader->HandOverRecordingOn();
  reader->UpdateInformation();
  if (!messages->Errors.empty())
  {
    return fail(messages->Errors);
  }

  filter->SetInputConnection(reader->GetOutputPort());
  filter->SetVelocityThreshold(options.Threshold);
  filter->SetWindow(options.Window);
  filter->SetWindowUnit(options.WindowUnit);
  filter->SetInterpolationMethod(options.Method);
  filter->SetCorrectTwitches(options.CorrectTwitches);
  filter->SetCorrectJumps(options.CorrectJumps);
  filter->SetLengthUnit(options.LengthUnit);
  filter->SetTreatZerosAsMissing(options.ZerosMissing);
  // Only what is printed or written is made: never the list of artifacts, the speeds only
  // when asked for.
  filter->ListArtifactsOff();
  filter->SetSummarizeSpeeds(!options.SpeedPercentiles.empty());
  const std::string problem = ChooseJoints(options, reader, filter);
  if (!problem.empty())
  {
    return fail({ problem });
  }
  // Correct once up front: a bad parameter stops here, before any file is touched.
  filter->Update();
  if (!messages->Errors.empty())
  {
    return fail(messages->Errors);
  }

  // The speed table is made ready beside its target first, and takes its place only once
  // the corrected recording is written: a failure leaves neither file behind.
  std::unique_ptr<jitter::AtomicFile> speeds;
  const bool printSpeeds = options.SpeedPercentiles == "-";
  if (!options.SpeedPercentiles.empty() && !printSpeeds)
  {
    try
    {
      speeds = std::make_unique<jitter::AtomicFile>(options.SpeedPercentiles);
      speeds->WriteText(
        SpeedPercentilesText(vtkTable::SafeDownCast(filter->GetOutputDataObject(2))));
    }
    catch (const jitter::Error& error)
    {
      return fail({ error.what() });
    }
  }

  writer->SetInputConnection(filter->GetOutputPort());
  writer->SetFileName(options.Output.c_str());
  if (!writer->Write() || !messages->Errors.empty())
  {
    if (messages->Errors.empty())
    {
      messages->Errors.push_back(options.Output + ": the table could not be written");
    }
    return fail(messages->Errors);
  }
  if (speeds)
  {
    try
    {
      speeds->Commit();
    }
    catch (const jitter::Error& error)
    {
      return fail({ error.what() });
    }
  }
  progress->Finish();
  if (printSpeeds)
  {
    std::cout << SpeedPercentilesText(vtkTable::SafeDownCast(filter->GetOutputDataObject(2)));
  }

  if (!options.Quiet)
  {
    for (const auto& warning : messages->Warnings)
    {
      std::cerr << "warning: " << warning << "\n";
    }
    vtkPolyData* output = filter->GetOutput();
    std::cout << "jumps=" << Total(output, vtkJointArrays::NumberOfJumps)
              << " twitches=" << Total(output, vtkJointArrays::NumberOfTwitches)
              << " corrected_points=" << Total(output, vtkJointArrays::NumberOfCorrectedPoints)
              << " poses=" << reader->GetNumberOfPoses()
              << " joints=" << reader->GetNumberOfJoints() << "\n";
  }
  return EndOfSuccessfulRun();
}
