// SPDX-License-Identifier: BSD-3-Clause
// matio, the library MAT files are read and written with (Mat.cxx), loaded the first time a
// MAT file is met rather than with every program: it brings some 35 libraries of its own
// (HDF5, then curl, GnuTLS, Kerberos...), which were two fifths of jitter-correct's start-up
// whatever the file.
#ifndef JitterMatioLibrary_h
#define JitterMatioLibrary_h

#include <matio.h>

#include <string>

namespace jitter
{

// matio's functions that Mat.cxx calls, with matio's own signatures.
struct MatioFunctions
{
  decltype(&::Mat_Close) Close = nullptr;
  decltype(&::Mat_CreateVer) CreateVer = nullptr;
  decltype(&::Mat_GetVersion) GetVersion = nullptr;
  decltype(&::Mat_LogInitFunc) LogInitFunc = nullptr;
  decltype(&::Mat_Open) Open = nullptr;
  decltype(&::Mat_VarCreate) VarCreate = nullptr;
  decltype(&::Mat_VarCreateStruct2) VarCreateStruct2 = nullptr;
  decltype(&::Mat_VarFree) VarFree = nullptr;
  decltype(&::Mat_VarGetCell) VarGetCell = nullptr;
  decltype(&::Mat_VarGetNumberOfFields) VarGetNumberOfFields = nullptr;
  decltype(&::Mat_VarGetStructFieldByIndex) VarGetStructFieldByIndex = nullptr;
  decltype(&::Mat_VarGetStructFieldnames) VarGetStructFieldnames = nullptr;
  decltype(&::Mat_VarRead) VarRead = nullptr;
  decltype(&::Mat_VarSetCell) VarSetCell = nullptr;
  decltype(&::Mat_VarSetStructFieldByIndex) VarSetStructFieldByIndex = nullptr;
  decltype(&::Mat_VarWrite) VarWrite = nullptr;
};

// matio, loaded on the first call (from any thread); throws jitter::Error, whose message
// starts with `what` (the file and what was being done with it), when it cannot be loaded.
const MatioFunctions& Matio(const std::string& what);

// matio once loaded: for the calls after the one that loaded it (else as Matio("MAT-file")).
const MatioFunctions& Matio();

} // namespace jitter

#endif
