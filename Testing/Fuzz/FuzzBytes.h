// SPDX-License-Identifier: BSD-3-Clause
// Reads a fuzzer's input as a stream of bytes and doubles; past its end, zeros.
#ifndef FuzzBytes_h
#define FuzzBytes_h

#include <cstddef>
#include <cstdint>
#include <cstring>

namespace jitter_fuzz
{

class Bytes
{
public:
  Bytes(const std::uint8_t* data, std::size_t size)
    : Data(data)
    , Size(size)
  {
  }
  std::uint8_t Byte() { return this->Offset < this->Size ? this->Data[this->Offset++] : 0; }
  double Double()
  {
    double value = 0.0;
    if (this->Offset + sizeof(double) <= this->Size)
    {
      std::memcpy(&value, this->Data + this->Offset, sizeof(double));
      this->Offset += sizeof(double);
    }
    return value;
  }
  bool Empty() const { return this->Offset >= this->Size; }

private:
  const std::uint8_t* Data;
  std::size_t Size;
  std::size_t Offset = 0;
};

} // namespace jitter_fuzz

#endif
