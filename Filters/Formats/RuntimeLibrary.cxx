// SPDX-License-Identifier: BSD-3-Clause
#include "RuntimeLibrary.h"

#include <dlfcn.h>

namespace jitter
{

RuntimeLibrary::RuntimeLibrary(const char* soname, const char* name, const char* package)
  : Description(std::string("the ") + name + " library (" + soname + ")")
{
  this->Handle = ::dlopen(soname, RTLD_NOW | RTLD_LOCAL);
  if (!this->Handle)
  {
    const char* why = ::dlerror();
    this->Why = std::string("the ") + name + " library (" + soname + ", Debian's package " +
                package + ") could not be loaded" + (why ? std::string(": ") + why : std::string());
  }
}

void* RuntimeLibrary::Symbol(const char* name)
{
  if (!this->Handle)
  {
    return nullptr;
  }
  void* symbol = ::dlsym(this->Handle, name);
  if (!symbol && this->Why.empty())
  {
    this->Why =
      this->Description + " has no " + name + ": not the version this program was built with";
  }
  return symbol;
}

} // namespace jitter
