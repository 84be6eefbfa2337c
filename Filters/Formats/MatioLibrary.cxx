// SPDX-License-Identifier: BSD-3-Clause
#include "MatioLibrary.h"

#include "RuntimeLibrary.h"

namespace jitter
{

namespace
{

void Find(RuntimeLibrary& library, MatioFunctions& f)
{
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
}

// JITTER_MATIO_SONAME: the library the build was configured with (CMake finds its soname), so
// that the same ABI is loaded as the headers describe.
const MatioFunctions& Loaded(const std::string* what)
{
  return LoadedFunctions<MatioFunctions>(
    JITTER_MATIO_SONAME, "matio", "libmatio11", &Find, what, "MAT-file");
}

} // namespace

const MatioFunctions& Matio(const std::string& what)
{
  return Loaded(&what);
}

const MatioFunctions& Matio()
{
  return Loaded(nullptr);
}

} // namespace jitter
