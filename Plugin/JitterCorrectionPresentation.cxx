// SPDX-License-Identifier: BSD-3-Clause
#include "JitterCorrectionPresentation.h"

#include "Labels.h"
#include "vtkJointArrays.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkSMInputProperty.h"
#include "vtkSMPropertyHelper.h"
#include "vtkSMProxy.h"
#include "vtkSMProxyManager.h"
#include "vtkSMSessionProxyManager.h"
#include "vtkSMSettings.h"
#include "vtkSmartPointer.h"

#include <cstring>
#include <string>

namespace
{
// The colour map ParaView makes for any array named ArtifactType, as an array-specific
// setting (the mechanism ParaView's own defaults use), at the lowest priority so that a
// user's saved colour map wins. The colours tell the labels apart for colour-blind eyes
// too: grey, vermilion, orange, blue, purple, in the order of the labels' values.
std::string ArtifactTypeColourMap()
{
  static const char* const colours[] = { "0.78, 0.78, 0.78", "0.84, 0.22, 0.0", "0.95, 0.62, 0.0",
    "0.0, 0.45, 0.70", "0.60, 0.35, 0.65" };
  static_assert(sizeof(colours) / sizeof(colours[0]) ==
                  sizeof(jitter::AllLabels) / sizeof(jitter::AllLabels[0]),
    "one colour per label");
  std::string annotations;
  std::string indexed;
  for (std::size_t i = 0; i < sizeof(colours) / sizeof(colours[0]); ++i)
  {
    const jitter::Label label = jitter::AllLabels[i];
    annotations += std::string(i ? ", " : "") + "\"" + std::to_string(static_cast<int>(label)) +
                   "\", \"" + jitter::LabelName(label) + "\"";
    indexed += std::string(i ? ",  " : "") + colours[i];
  }
  return std::string(R"json({
  "array_lookup_tables": {
    ")json") +
         vtkJointArrays::ArtifactType + R"json(": {
      "PVLookupTable": {
        "IndexedLookup": 1,
        "AnnotationsInitialized": 1,
        "Annotations": [)json" +
         annotations + R"json(],
        "IndexedColors": [)json" +
         indexed + R"json(]
      }
    }
  }
})json";
}

constexpr double JointSize = 10.0; // pixels
constexpr double BoneWidth = 3.0;  // pixels

bool IsCorrectedOutput(vtkSMProxy* representation)
{
  auto* input = vtkSMInputProperty::SafeDownCast(representation->GetProperty("Input"));
  if (!input || input->GetNumberOfProxies() != 1 || input->GetOutputPortForConnection(0) != 0)
  {
    return false;
  }
  vtkSMProxy* producer = input->GetProxy(0);
  return producer && producer->GetXMLGroup() && producer->GetXMLName() &&
         std::strcmp(producer->GetXMLGroup(), "filters") == 0 &&
         std::strcmp(producer->GetXMLName(), "JitterCorrection") == 0;
}

void SetIfPresent(vtkSMProxy* proxy, const char* name, double value)
{
  if (proxy->GetProperty(name))
  {
    vtkSMPropertyHelper(proxy, name).Set(value);
  }
}

// A representation of the corrected output has just been made: a geometry (render view)
// one gets larger joints and bones. Other views and other filters are left alone.
void OnRegistered(vtkObject*, unsigned long, void*, void* callData)
{
  const auto* info = static_cast<vtkSMProxyManager::RegisteredProxyInformation*>(callData);
  if (!info || info->Type != vtkSMProxyManager::RegisteredProxyInformation::PROXY || !info->Proxy ||
      !info->GroupName || std::strcmp(info->GroupName, "representations") != 0 ||
      !info->Proxy->GetProperty("PointSize") || !IsCorrectedOutput(info->Proxy))
  {
    return;
  }
  SetIfPresent(info->Proxy, "PointSize", JointSize);
  SetIfPresent(info->Proxy, "RenderPointsAsSpheres", 1);
  SetIfPresent(info->Proxy, "LineWidth", BoneWidth);
  info->Proxy->UpdateVTKObjects();
}

vtkCallbackCommand* RegistrationObserver()
{
  static const vtkSmartPointer<vtkCallbackCommand> command = []
  {
    auto c = vtkSmartPointer<vtkCallbackCommand>::New();
    c->SetCallback(&OnRegistered);
    return c;
  }();
  return command;
}

void WatchActiveSession()
{
  vtkSMSessionProxyManager* session =
    vtkSMProxyManager::GetProxyManager()->GetActiveSessionProxyManager();
  if (session && !session->HasObserver(vtkCommand::RegisterEvent, RegistrationObserver()))
  {
    session->AddObserver(vtkCommand::RegisterEvent, RegistrationObserver());
  }
}

void OnActiveSessionChanged(vtkObject*, unsigned long, void*, void*)
{
  WatchActiveSession();
}
} // namespace

void JitterCorrectionPresentationInitialize()
{
  vtkSMSettings::GetInstance()->AddCollectionFromString(ArtifactTypeColourMap(), 0.0);
  if (!vtkSMProxyManager::IsInitialized())
  {
    return;
  }
  static const vtkSmartPointer<vtkCallbackCommand> sessionObserver = []
  {
    auto c = vtkSmartPointer<vtkCallbackCommand>::New();
    c->SetCallback(&OnActiveSessionChanged);
    vtkSMProxyManager::GetProxyManager()->AddObserver(vtkSMProxyManager::ActiveSessionChanged, c);
    return c;
  }();
  WatchActiveSession();
}
