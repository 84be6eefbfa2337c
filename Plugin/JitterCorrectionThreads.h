// SPDX-License-Identifier: BSD-3-Clause
// Run when the plugin is loaded (paraview_add_plugin INITIALIZERS), in every process of
// ParaView (client, server, pvpython, pvbatch ranks).
#ifndef JitterCorrectionThreads_h
#define JitterCorrectionThreads_h

// ParaView's SMP backend is Sequential unless VTK_SMP_BACKEND_IN_USE says otherwise: the
// reader, the filter and the writer then run their executions on the cores anyway
// (SmpThreads.h), the user's choice of backend standing when there is one.
void JitterCorrectionThreadsInitialize();

#endif
