// SPDX-License-Identifier: BSD-3-Clause
#include "AtomicFile.h"

#include "JitterError.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace jitter
{
namespace
{

std::string SystemError(const std::string& path, const char* what)
{
  return path + ": " + what + ": " + std::strerror(errno);
}

constexpr std::size_t FlushSize = 1 << 20;

} // namespace

struct AtomicFile::Internals
{
  std::string Path;
  std::string Temporary;
  int Descriptor = -1;
  std::string Buffer;

  [[noreturn]] void Fail(const char* what)
  {
    const std::string message = SystemError(this->Path, what);
    this->Abandon();
    throw Error(message);
  }

  void Abandon()
  {
    if (this->Descriptor >= 0)
    {
      ::close(this->Descriptor);
      this->Descriptor = -1;
    }
    if (!this->Temporary.empty())
    {
      ::unlink(this->Temporary.c_str());
      this->Temporary.clear();
    }
  }

  void WriteAll(const char* data, std::size_t left)
  {
    if (this->Descriptor < 0)
    {
      throw Error(this->Path + ": the file was already committed or abandoned");
    }
    while (left > 0)
    {
      const ssize_t written = ::write(this->Descriptor, data, left);
      if (written < 0)
      {
        if (errno == EINTR)
        {
          continue;
        }
        this->Fail("write failed");
      }
      data += written;
      left -= static_cast<std::size_t>(written);
    }
  }

  void Flush()
  {
    this->WriteAll(this->Buffer.data(), this->Buffer.size());
    this->Buffer.clear();
  }

  void FlushIfFull()
  {
    if (this->Buffer.size() >= FlushSize)
    {
      this->Flush();
    }
  }
};

AtomicFile::AtomicFile(const std::string& path)
  : Internal(new Internals)
{
  Internals& in = *this->Internal;
  in.Path = path;
  struct stat info;
  if (::stat(path.c_str(), &info) == 0 && S_ISDIR(info.st_mode))
  {
    throw Error(path + ": is a directory, cannot write a table there");
  }
  in.Temporary = path + ".tmp-XXXXXX";
  in.Descriptor = ::mkstemp(in.Temporary.data());
  if (in.Descriptor < 0)
  {
    in.Temporary.clear();
    throw Error(SystemError(path, "cannot create a file in its directory"));
  }
  in.Buffer.reserve(FlushSize + (1 << 16));
}

AtomicFile::~AtomicFile()
{
  this->Internal->Abandon();
}

void AtomicFile::Wrote()
{
  this->Internal->FlushIfFull();
}

std::string& AtomicFile::Pending()
{
  return this->Internal->Buffer;
}

const std::string& AtomicFile::Path() const
{
  return this->Internal->Path;
}

void AtomicFile::WriteText(std::string_view text)
{
  // Small pieces are gathered into one write; a block of rows (hundreds of KB) is no
  // fewer system calls for being copied first.
  constexpr std::size_t Direct = std::size_t(64) << 10;
  if (text.size() < Direct)
  {
    this->Internal->Buffer += text;
    this->Internal->FlushIfFull();
    return;
  }
  this->Internal->Flush(); // large text goes straight to the file, not through a copy
  this->Internal->WriteAll(text.data(), text.size());
}

void AtomicFile::WriteAt(std::size_t offset, const std::string& bytes)
{
  Internals& in = *this->Internal;
  in.Flush();
  std::size_t done = 0;
  while (done < bytes.size())
  {
    const ssize_t written = ::pwrite(
      in.Descriptor, bytes.data() + done, bytes.size() - done, static_cast<off_t>(offset + done));
    if (written < 0)
    {
      if (errno == EINTR)
      {
        continue;
      }
      in.Fail("write failed");
    }
    done += static_cast<std::size_t>(written);
  }
}

void AtomicFile::Commit()
{
  Internals& in = *this->Internal;
  in.Flush();
  // mkstemp creates 0600; give the result the permissions an ordinary new file would get.
  const mode_t mask = ::umask(0);
  ::umask(mask);
  if (::fchmod(in.Descriptor, 0666 & ~mask) != 0)
  {
    in.Fail("cannot set permissions");
  }
  if (::fsync(in.Descriptor) != 0)
  {
    in.Fail("cannot flush to disk");
  }
  const int descriptor = in.Descriptor;
  in.Descriptor = -1;
  if (::close(descriptor) != 0)
  {
    in.Fail("cannot close");
  }
  if (std::rename(in.Temporary.c_str(), in.Path.c_str()) != 0)
  {
    in.Fail("cannot replace");
  }
  in.Temporary.clear();
}

void WriteFileAtomically(const std::string& path, const std::string& content)
{
  AtomicFile writer(path);
  writer.WriteText(content);
  writer.Commit();
}

} // namespace jitter
