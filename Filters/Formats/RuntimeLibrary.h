// SPDX-License-Identifier: BSD-3-Clause
// A library opened when a file that needs it is met rather than with every program (matio
// for MAT files, libzip for XLSX ones: MatioLibrary.h, ZipLibrary.h), by the soname the
// build found, so that the library loaded is the one its headers describe.
#ifndef JitterRuntimeLibrary_h
#define JitterRuntimeLibrary_h

#include "JitterError.h"

#include <string>

namespace jitter
{

class RuntimeLibrary
{
public:
  // Opens `soname`; `name` and `package` (the library and its Debian package) say what is
  // missing when it cannot be. Kept open for the process's life: the library's objects
  // outlive any one call.
  RuntimeLibrary(const char* soname, const char* name, const char* package);
  RuntimeLibrary(const RuntimeLibrary&) = delete;
  RuntimeLibrary& operator=(const RuntimeLibrary&) = delete;

  // `function` found under `name`, with the type it is given here (its declaration in the
  // library's header); null, and Problem() saying so, when the library lacks it.
  template<typename Function>
  void Find(Function& function, const char* name)
  {
    function = reinterpret_cast<Function>(this->Symbol(name));
  }

  // Why the library or one of its functions cannot be had; empty when all were found.
  const std::string& Problem() const { return this->Why; }

private:
  void* Symbol(const char* name);

  void* Handle = nullptr;
  std::string Description; // "the matio library (libmatio.so.11)"
  std::string Why;
};

// The functions `find(library, functions)` finds in the library `soname`: looked for once
// per process, the first time they are asked for (from any thread). Throws jitter::Error
// "<what>: <why>" when the library or one of them cannot be had. `what` says which file
// and what was being done with it; null for `fallback`, cheaper once they are loaded.
template<typename Functions, typename Find>
const Functions& LoadedFunctions(const char* soname, const char* name, const char* package,
  Find find, const std::string* what, const char* fallback)
{
  struct Loaded
  {
    Functions Table;
    std::string Problem;
  };
  static const Loaded loaded = [&]
  {
    RuntimeLibrary library(soname, name, package);
    Loaded found;
    find(library, found.Table);
    found.Problem = library.Problem();
    return found;
  }();
  if (!loaded.Problem.empty())
  {
    throw Error((what ? *what : std::string(fallback)) + ": " + loaded.Problem);
  }
  return loaded.Table;
}

} // namespace jitter

#endif
