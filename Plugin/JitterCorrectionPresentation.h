// SPDX-License-Identifier: BSD-3-Clause
// How ParaView shows the filter's result unless the user says otherwise. Run when the
// plugin is loaded (paraview_add_plugin INITIALIZERS).
#ifndef JitterCorrectionPresentation_h
#define JitterCorrectionPresentation_h

// `ArtifactType` gets a categorical colour map whose legend names the five labels (none,
// twitch, jump, held, detected), and the corrected skeleton's joints are drawn as spheres
// large enough to see, its bones as thicker lines.
void JitterCorrectionPresentationInitialize();

#endif
