// SPDX-License-Identifier: BSD-3-Clause
// libzip, the library XLSX workbooks are read and written with (Xlsx.cxx), loaded the first
// time an XLSX file is met rather than with every program: it brings OpenSSL's libcrypto,
// and the two were a tenth of jitter-correct's start-up whatever the file.
#ifndef JitterZipLibrary_h
#define JitterZipLibrary_h

#include <zip.h>

#include <string>

namespace jitter
{

// libzip's functions that Xlsx.cxx calls, with libzip's own signatures.
struct ZipFunctions
{
  decltype(&::zip_close) Close = nullptr;
  decltype(&::zip_discard) Discard = nullptr;
  decltype(&::zip_error_code_zip) ErrorCodeZip = nullptr;
  decltype(&::zip_error_fini) ErrorFini = nullptr;
  decltype(&::zip_error_init) ErrorInit = nullptr;
  decltype(&::zip_error_set) ErrorSet = nullptr;
  decltype(&::zip_error_strerror) ErrorStrerror = nullptr;
  decltype(&::zip_error_to_data) ErrorToData = nullptr;
  decltype(&::zip_fclose) Fclose = nullptr;
  decltype(&::zip_file_add) FileAdd = nullptr;
  decltype(&::zip_file_get_error) FileGetError = nullptr;
  decltype(&::zip_file_set_mtime) FileSetMtime = nullptr;
  decltype(&::zip_fopen_index) FopenIndex = nullptr;
  decltype(&::zip_fread) Fread = nullptr;
  decltype(&::zip_get_error) GetError = nullptr;
  decltype(&::zip_name_locate) NameLocate = nullptr;
  decltype(&::zip_open_from_source) OpenFromSource = nullptr;
  decltype(&::zip_set_file_compression) SetFileCompression = nullptr;
  decltype(&::zip_source_buffer) SourceBuffer = nullptr;
  decltype(&::zip_source_buffer_create) SourceBufferCreate = nullptr;
  decltype(&::zip_source_file_create) SourceFileCreate = nullptr;
  decltype(&::zip_source_free) SourceFree = nullptr;
  decltype(&::zip_source_function_create) SourceFunctionCreate = nullptr;
  decltype(&::zip_source_make_command_bitmap) SourceMakeCommandBitmap = nullptr;
  decltype(&::zip_stat_index) StatIndex = nullptr;
  decltype(&::zip_stat_init) StatInit = nullptr;
  decltype(&::zip_strerror) Strerror = nullptr;
};

// libzip, loaded on the first call (from any thread); throws jitter::Error, whose message
// starts with `what` (the file and what was being done with it), when it cannot be loaded.
const ZipFunctions& LibZip(const std::string& what);

// libzip once loaded: for the calls after the one that loaded it (else as LibZip("XLSX file")).
const ZipFunctions& LibZip();

} // namespace jitter

#endif
