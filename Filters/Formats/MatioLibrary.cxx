// SPDX-License-Identifier: BSD-3-Clause
#include "MatioLibrary.h"

#include "JitterError.h"
#include "RuntimeLibrary.h"

namespace jitter
{

namespace
{

// Loads matio and finds its functions; `Problem` says why not, empty once loaded.
struct LoadedMatio
{
  MatioFunctions Functions;
  std::string Problem;

  LoadedMatio()
  {
    // JITTER_MATIO_SONAME: the library the build was configured with (CMake finds its
    // soname), so that the same ABI is loaded as the headers describe.
    RuntimeLibrary library(JITTER_MATIO_SONAME, "matio", "libmatio11");
    MatioFunctions& f = this->Functions;
    library.Find(f.Close, "Mat_Close");
    library.Find(f.CreateVer, "Mat_CreateVer");
    library.Find(f.GetVersion, "Mat_GetVersion");
    library.Find(f.LogInitFunc, "Mat_LogInitFunc");
    library.Find(f.Open, "Mat_Open");
    library.Find(f.VarCreate, "Mat_VarCreate");
    library.Find(f.VarCreateStruct2, "Mat_VarCreateStruct2");
    library.Find(f.VarFree, "Mat_VarFree");
    library.Find(f.VarGetCell, "Mat_VarGetCell");
    library.Find(f.VarGetNumberOfFields, "Mat_VarGetNumberOfFields");
    library.Find(f.VarGetStructFieldByIndex, "Mat_VarGetStructFieldByIndex");
    library.Find(f.VarGetStructFieldnames, "Mat_VarGetStructFieldnames");
    library.Find(f.VarRead, "Mat_VarRead");
    library.Find(f.VarSetCell, "Mat_VarSetCell");
    library.Find(f.VarSetStructFieldByIndex, "Mat_VarSetStructFieldByIndex");
    library.Find(f.VarWrite, "Mat_VarWrite");
    this->Problem = library.Problem();
  }
};

const LoadedMatio& Loaded()
{
  static const LoadedMatio loaded; // once, whichever thread comes first (C++11 statics)
  return loaded;
}

} // namespace

const MatioFunctions& Matio(const std::string& what)
{
  const LoadedMatio& loaded = Loaded();
  if (!loaded.Problem.empty())
  {
    throw Error(what + ": " + loaded.Problem);
  }
  return loaded.Functions;
}

const MatioFunctions& Matio()
{
  const LoadedMatio& loaded = Loaded();
  return loaded.Problem.empty() ? loaded.Functions : Matio("MAT-file");
}

} // namespace jitter
