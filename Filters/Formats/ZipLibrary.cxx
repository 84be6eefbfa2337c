// SPDX-License-Identifier: BSD-3-Clause
#include "ZipLibrary.h"

#include "RuntimeLibrary.h"

namespace jitter
{

namespace
{

void Find(RuntimeLibrary& library, ZipFunctions& f)
{
  library.Find(f.Close, "zip_close");
  library.Find(f.Discard, "zip_discard");
  library.Find(f.ErrorCodeZip, "zip_error_code_zip");
  library.Find(f.ErrorFini, "zip_error_fini");
  library.Find(f.ErrorInit, "zip_error_init");
  library.Find(f.ErrorSet, "zip_error_set");
  library.Find(f.ErrorStrerror, "zip_error_strerror");
  library.Find(f.ErrorToData, "zip_error_to_data");
  library.Find(f.Fclose, "zip_fclose");
  library.Find(f.FileAdd, "zip_file_add");
  library.Find(f.FileGetError, "zip_file_get_error");
  library.Find(f.FileSetMtime, "zip_file_set_mtime");
  library.Find(f.FopenIndex, "zip_fopen_index");
  library.Find(f.Fread, "zip_fread");
  library.Find(f.GetError, "zip_get_error");
  library.Find(f.NameLocate, "zip_name_locate");
  library.Find(f.OpenFromSource, "zip_open_from_source");
  library.Find(f.SetFileCompression, "zip_set_file_compression");
  library.Find(f.SourceBuffer, "zip_source_buffer");
  library.Find(f.SourceBufferCreate, "zip_source_buffer_create");
  library.Find(f.SourceFileCreate, "zip_source_file_create");
  library.Find(f.SourceFree, "zip_source_free");
  library.Find(f.SourceFunctionCreate, "zip_source_function_create");
  library.Find(f.SourceMakeCommandBitmap, "zip_source_make_command_bitmap");
  library.Find(f.StatIndex, "zip_stat_index");
  library.Find(f.StatInit, "zip_stat_init");
  library.Find(f.Strerror, "zip_strerror");
}

// JITTER_ZIP_SONAME: the library the build was configured with (CMake finds its soname), so
// that the same ABI is loaded as the headers describe.
const ZipFunctions& Loaded(const std::string* what)
{
  return LoadedFunctions<ZipFunctions>(
    JITTER_ZIP_SONAME, "libzip", "libzip4", &Find, what, "XLSX file");
}

} // namespace

const ZipFunctions& LibZip(const std::string& what)
{
  return Loaded(&what);
}

const ZipFunctions& LibZip()
{
  return Loaded(nullptr);
}

} // namespace jitter
