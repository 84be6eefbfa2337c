// SPDX-License-Identifier: BSD-3-Clause
#include "MatioLibrary.h"

#include "JitterError.h"

#include <dlfcn.h>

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
    void* library = ::dlopen(JITTER_MATIO_SONAME, RTLD_NOW | RTLD_LOCAL);
    if (!library)
    {
      const char* why = ::dlerror();
      this->Problem = std::string("the matio library (") + JITTER_MATIO_SONAME +
                      ", Debian's package libmatio11) could not be loaded" +
                      (why ? std::string(": ") + why : std::string());
      return;
    }
    // Kept loaded for the process's life: matio's objects outlive any one call.
    MatioFunctions& f = this->Functions;
    this->Find(library, f.Close, "Mat_Close");
    this->Find(library, f.CreateVer, "Mat_CreateVer");
    this->Find(library, f.GetVersion, "Mat_GetVersion");
    this->Find(library, f.LogInitFunc, "Mat_LogInitFunc");
    this->Find(library, f.Open, "Mat_Open");
    this->Find(library, f.VarCreate, "Mat_VarCreate");
    this->Find(library, f.VarCreateStruct2, "Mat_VarCreateStruct2");
    this->Find(library, f.VarFree, "Mat_VarFree");
    this->Find(library, f.VarGetCell, "Mat_VarGetCell");
    this->Find(library, f.VarGetNumberOfFields, "Mat_VarGetNumberOfFields");
    this->Find(library, f.VarGetStructFieldByIndex, "Mat_VarGetStructFieldByIndex");
    this->Find(library, f.VarGetStructFieldnames, "Mat_VarGetStructFieldnames");
    this->Find(library, f.VarRead, "Mat_VarRead");
    this->Find(library, f.VarSetCell, "Mat_VarSetCell");
    this->Find(library, f.VarSetStructFieldByIndex, "Mat_VarSetStructFieldByIndex");
    this->Find(library, f.VarWrite, "Mat_VarWrite");
  }

  template<typename Function>
  void Find(void* library, Function& function, const char* name)
  {
    function = reinterpret_cast<Function>(::dlsym(library, name));
    if (!function && this->Problem.empty())
    {
      this->Problem = std::string("the matio library (") + JITTER_MATIO_SONAME + ") has no " +
                      name + ": not the version this program was built with";
    }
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
