// SPDX-License-Identifier: BSD-3-Clause
#include "Methods.h"

namespace jitter
{
namespace
{

template<typename Entry, std::size_t N, typename Value>
const Entry* FindValue(const Entry (&table)[N], Value value)
{
  for (const Entry& entry : table)
  {
    if (entry.Value == value)
    {
      return &entry;
    }
  }
  return nullptr;
}

template<typename Entry, std::size_t N>
const Entry* FindName(const Entry (&table)[N], std::string_view name)
{
  for (const Entry& entry : table)
  {
    if (name == entry.Name)
    {
      return &entry;
    }
  }
  return nullptr;
}

template<typename Entry, std::size_t N>
std::string Choices(const Entry (&table)[N])
{
  std::string text;
  for (std::size_t i = 0; i < N; ++i)
  {
    text += i == 0 ? "" : i + 1 == N ? " or " : ", ";
    text +=
      std::string(table[i].Label) + " (" + std::to_string(static_cast<int>(table[i].Value)) + ")";
  }
  return text;
}

} // namespace

const MethodInfo* FindMethod(Method method)
{
  return FindValue(MethodTable, method);
}

const WindowUnitInfo* FindWindowUnit(WindowUnit unit)
{
  return FindValue(WindowUnitTable, unit);
}

const MethodInfo* FindMethod(std::string_view name)
{
  for (const MethodInfo& entry : MethodTable)
  {
    if (name == entry.Name || (entry.Alias && name == entry.Alias))
    {
      return &entry;
    }
  }
  return nullptr;
}

const WindowUnitInfo* FindWindowUnit(std::string_view name)
{
  return FindName(WindowUnitTable, name);
}

std::string MethodChoices()
{
  return Choices(MethodTable);
}

std::string WindowUnitChoices()
{
  return Choices(WindowUnitTable);
}

} // namespace jitter
