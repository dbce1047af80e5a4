#include "cmLegacyVTKParsing.h"

#include <vtkBitArray.h>
#include <vtkByteSwap.h>
#include <vtkCellType.h>
#include <vtkDataArray.h>
#include <vtkErrorCode.h>
#include <vtkIdTypeArray.h>
#include <vtkStringArray.h>

#include <algorithm>
#include <cfloat>
#include <charconv>
#include <climits>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <memory>
#include <type_traits>

namespace cm
{
namespace io
{
namespace legacy
{

namespace
{

bool IsSpace(char c)
{
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f';
}

char Lower(char c)
{
  return c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c;
}

// Bytes per value of `type` in a binary file (vtkIdType values are written as 4-byte ints).
size_t BinarySize(int type)
{
  switch (type)
  {
    case VTK_ID_TYPE:
      return 4;
    case VTK_BIT:
    case VTK_STRING:
      return 0; // not a fixed size
    default:
      return static_cast<size_t>(vtkDataArray::GetDataTypeSize(type));
  }
}

std::string ValueOf(const Block& block, size_t index)
{
  return "value " + std::to_string(index + 1) + " of " + block.Keyword;
}

template<typename T>
bool ParseValue(std::string_view token, T& value)
{
  if (!token.empty() && token.front() == '+')
  {
    token.remove_prefix(1);
  }
  const char* end = token.data() + token.size();
  const auto result = std::from_chars(token.data(), end, value);
  return !token.empty() && result.ec == std::errc() && result.ptr == end;
}

// Floating-point values: NaN and infinities are data in attributes but errors in coordinates; a value beyond
// the type's range is an error, one below its smallest becomes 0 or a subnormal, as IEEE rounding gives.
template<typename T>
NumberStatus ParseReal(std::string_view token, T& value)
{
  if (!token.empty() && token.front() == '+')
  {
    token.remove_prefix(1);
  }
  const char* end = token.data() + token.size();
  const auto result = std::from_chars(token.data(), end, value, std::chars_format::general);
  if (token.empty() || result.ptr != end ||
    (result.ec != std::errc() && result.ec != std::errc::result_out_of_range))
  {
    return NumberStatus::NotANumber;
  }
  if (result.ec == std::errc::result_out_of_range)
  {
    double wide = 0.0;
    const NumberStatus status = ParseCoordinate(token, wide);
    if (status != NumberStatus::Ok || std::fabs(wide) > static_cast<double>(std::numeric_limits<T>::max()))
    {
      return NumberStatus::Overflow;
    }
    value = static_cast<T>(wide);
    return NumberStatus::Ok;
  }
  return std::isfinite(value) ? NumberStatus::Ok : NumberStatus::NotFinite;
}

[[noreturn]] void FailTruncated(const Cursor& cursor, const Block& block, size_t found, size_t expected)
{
  cursor.FailAt(cursor.ContentEnd(),
    "the file ends inside " + block.Keyword + ": " + std::to_string(found) + " of " + std::to_string(expected) +
      " values read (truncated file)");
}

template<typename T>
void ReadASCII(Cursor& cursor, const Block& block, T* out, size_t count)
{
  for (size_t i = 0; i < count; ++i)
  {
    const std::string_view token = cursor.NextToken();
    if (token.empty())
    {
      FailTruncated(cursor, block, i, count);
    }
    const size_t at = static_cast<size_t>(cursor.Position() - token.size());
    if constexpr (std::is_floating_point<T>::value)
    {
      const NumberStatus status = ParseReal(token, out[i]);
      if (status == NumberStatus::NotFinite && !block.Coordinates)
      {
        continue;
      }
      if (status != NumberStatus::Ok)
      {
        const std::string what = block.Coordinates
          ? "coordinate " + Quote(token) + " of point " + std::to_string(i / 3) + " (POINTS)"
          : ValueOf(block, i) + " " + Quote(token);
        cursor.FailAt(at,
          what + " " +
            (status == NumberStatus::Overflow && sizeof(T) == 4 ? "is too large (overflows a float)"
                                                                : CoordinateProblem(status)));
      }
    }
    else if (!ParseValue(token, out[i]))
    {
      cursor.FailAt(at, ValueOf(block, i) + " " + Quote(token) + " is not an integer of its type's range");
    }
  }
}

template<typename T>
void ReadBinary(Cursor& cursor, const Block& block, T* out, size_t count)
{
  const char* bytes = cursor.Bytes(count * sizeof(T));
  if (!bytes)
  {
    FailTruncated(cursor, block, cursor.Remaining() / sizeof(T), count);
  }
  std::memcpy(out, bytes, count * sizeof(T));
  vtkByteSwap::SwapBERange(out, count);
  if constexpr (std::is_floating_point<T>::value)
  {
    if (block.Coordinates)
    {
      for (size_t i = 0; i < count; ++i)
      {
        if (!std::isfinite(out[i]))
        {
          cursor.Fail(block.Keyword + ": coordinate " + std::to_string(i % 3) + " of point " +
            std::to_string(i / 3) + " is not finite (NaN or infinity)");
        }
      }
    }
  }
}

template<typename T>
void ReadValues(Cursor& cursor, const Block& block, T* out, size_t count)
{
  if (cursor.Binary)
  {
    ReadBinary(cursor, block, out, count);
  }
  else
  {
    ReadASCII(cursor, block, out, count);
  }
}

// vtkIdType values: 4-byte ints in binary files.
void ReadIdValues(Cursor& cursor, const Block& block, vtkIdType* out, size_t count)
{
  if (!cursor.Binary)
  {
    ReadASCII(cursor, block, out, count);
    return;
  }
  // Not a std::vector: zero-filling the copy cost as much as reading it.
  std::unique_ptr<int[]> values(new int[count]);
  ReadBinary(cursor, block, values.get(), count);
  std::copy(values.get(), values.get() + count, out);
}

// Ids stored in another integer type in a binary file; values beyond vtkIdType wrap to negative ids, which the
// caller's range checks reject.
template<typename T>
void ReadIdsAs(Cursor& cursor, const Block& block, vtkIdType* out, size_t count)
{
  if constexpr (std::is_same<T, vtkIdType>::value)
  {
    ReadBinary(cursor, block, out, count); // 64-bit offsets and connectivity (5.x files): no copy
  }
  else
  {
    std::unique_ptr<T[]> values(new T[count]);
    ReadBinary(cursor, block, values.get(), count);
    for (size_t i = 0; i < count; ++i)
    {
      out[i] = static_cast<vtkIdType>(values[i]);
    }
  }
}

int HexDigit(char c)
{
  if (c >= '0' && c <= '9')
  {
    return c - '0';
  }
  c = Lower(c);
  return c >= 'a' && c <= 'f' ? c - 'a' + 10 : -1;
}

vtkSmartPointer<vtkAbstractArray> ReadBits(Cursor& cursor, const Block& block, size_t count)
{
  auto bits = vtkSmartPointer<vtkBitArray>::New();
  bits->SetNumberOfValues(static_cast<vtkIdType>(count));
  if (cursor.Binary)
  {
    const char* bytes = cursor.Bytes((count + 7) / 8);
    if (!bytes)
    {
      FailTruncated(cursor, block, cursor.Remaining() * 8, count);
    }
    std::memcpy(bits->GetPointer(0), bytes, (count + 7) / 8);
    return bits;
  }
  std::vector<int> values(count);
  ReadASCII(cursor, block, values.data(), count);
  for (size_t i = 0; i < count; ++i)
  {
    bits->SetValue(static_cast<vtkIdType>(i), values[i] != 0);
  }
  return bits;
}

// Strings: one encoded line each in ASCII; in binary a length (its two top bits say how many bytes it takes,
// big-endian) then the bytes.
vtkSmartPointer<vtkAbstractArray> ReadStrings(Cursor& cursor, const Block& block, size_t count)
{
  auto strings = vtkSmartPointer<vtkStringArray>::New();
  strings->SetNumberOfValues(static_cast<vtkIdType>(count));
  for (size_t i = 0; i < count; ++i)
  {
    if (!cursor.Binary)
    {
      std::string_view line;
      if (!cursor.RawLine(line))
      {
        FailTruncated(cursor, block, i, count);
      }
      strings->SetValue(static_cast<vtkIdType>(i), DecodeName(line));
      continue;
    }
    const unsigned char* head = reinterpret_cast<const unsigned char*>(cursor.Bytes(1));
    if (!head)
    {
      FailTruncated(cursor, block, i, count);
    }
    const size_t extra = (head[0] >> 6) == 3 ? 0 : (head[0] >> 6) == 2 ? 1 : (head[0] >> 6) == 1 ? 3 : 7;
    const unsigned char* rest = reinterpret_cast<const unsigned char*>(cursor.Bytes(extra));
    if (!rest)
    {
      FailTruncated(cursor, block, i, count);
    }
    unsigned long long length = (head[0] >> 6) == 0 ? head[0] : head[0] & 0x3f;
    for (size_t k = 0; k < extra; ++k)
    {
      length = (length << 8) | rest[k];
    }
    const char* text = length <= cursor.Remaining() ? cursor.Bytes(static_cast<size_t>(length)) : nullptr;
    if (!text)
    {
      cursor.Fail(block.Keyword + ": string " + std::to_string(i) + " of " + std::to_string(length) +
        " bytes runs past the end of the file (truncated file)");
    }
    strings->SetValue(static_cast<vtkIdType>(i), std::string(text, static_cast<size_t>(length)));
  }
  return strings;
}

} // namespace

bool Is(std::string_view token, const char* lowerName)
{
  const size_t n = std::strlen(lowerName);
  if (token.size() != n)
  {
    return false;
  }
  for (size_t i = 0; i < n; ++i)
  {
    if (Lower(token[i]) != lowerName[i])
    {
      return false;
    }
  }
  return true;
}

std::string DecodeName(std::string_view name)
{
  std::string decoded;
  decoded.reserve(name.size());
  for (size_t i = 0; i < name.size(); ++i)
  {
    if (name[i] == '%' && i + 2 < name.size() && HexDigit(name[i + 1]) >= 0 && HexDigit(name[i + 2]) >= 0)
    {
      decoded.push_back(static_cast<char>(HexDigit(name[i + 1]) * 16 + HexDigit(name[i + 2])));
      i += 2;
    }
    else
    {
      decoded.push_back(name[i]);
    }
  }
  return decoded;
}

Cursor::Cursor(const std::string& fileName, std::string_view text)
  : Name(fileName)
  , Text(text)
{
}

FileBytes ReadFileBytes(const std::string& fileName)
{
  std::ifstream stream = OpenForReading(fileName.c_str());
  stream.seekg(0, std::ios::end);
  const std::streamoff size = stream.tellg();
  stream.seekg(0, std::ios::beg);
  FileBytes file;
  if (size > 0)
  {
    file.Data.reset(new char[static_cast<size_t>(size)]);
    stream.read(file.Data.get(), size);
    file.Size = static_cast<size_t>(stream.gcount());
  }
  if (stream.bad())
  {
    throw ReadError{ vtkErrorCode::CannotOpenFileError, "cannot read '" + fileName + "': a read error occurred" };
  }
  return file;
}

size_t Cursor::ContentEnd() const
{
  size_t end = this->Text.size();
  while (end > 0 && IsSpace(this->Text[end - 1]))
  {
    --end;
  }
  return end > 0 ? end - 1 : 0;
}

long long Cursor::LineOf(size_t pos) const
{
  pos = std::min(pos, this->Text.size());
  long long line = 1;
  for (const char* p = this->Text.data();
       (p = static_cast<const char*>(std::memchr(p, '\n', static_cast<size_t>(this->Text.data() + pos - p)))); ++p)
  {
    ++line;
  }
  return line;
}

void Cursor::Fail(const std::string& message, unsigned long code) const
{
  this->FailAt(this->LineStart, message, code);
}

void Cursor::FailAt(size_t pos, const std::string& message, unsigned long code) const
{
  throw ReadError{ code == 0 ? static_cast<unsigned long>(vtkErrorCode::FileFormatError) : code,
    "cannot read '" + this->Name + "': line " + std::to_string(this->LineOf(pos)) + ": " + message };
}

bool Cursor::RawLine(std::string_view& line)
{
  if (this->Pos >= this->Text.size())
  {
    return false;
  }
  const char* start = this->Text.data() + this->Pos;
  const char* newline = static_cast<const char*>(std::memchr(start, '\n', this->Text.size() - this->Pos));
  const size_t length = newline ? static_cast<size_t>(newline - start) : this->Text.size() - this->Pos;
  this->LineStart = this->Pos;
  this->Pos += length + (newline ? 1 : 0);
  line = std::string_view(start, length);
  if (!line.empty() && line.back() == '\r')
  {
    line.remove_suffix(1);
  }
  return true;
}

bool Cursor::NextLine(std::vector<std::string_view>& words)
{
  words.clear();
  while (this->Pos < this->Text.size() && IsSpace(this->Text[this->Pos]))
  {
    ++this->Pos;
  }
  std::string_view line;
  if (!this->RawLine(line))
  {
    this->LineStart = this->Text.size();
    return false;
  }
  size_t i = 0;
  while (i < line.size())
  {
    while (i < line.size() && IsSpace(line[i]))
    {
      ++i;
    }
    const size_t start = i;
    while (i < line.size() && !IsSpace(line[i]))
    {
      ++i;
    }
    if (i > start)
    {
      words.push_back(line.substr(start, i - start));
    }
  }
  return true;
}

std::string_view Cursor::NextToken()
{
  const size_t size = this->Text.size();
  while (this->Pos < size && IsSpace(this->Text[this->Pos]))
  {
    ++this->Pos;
  }
  const size_t start = this->Pos;
  while (this->Pos < size && !IsSpace(this->Text[this->Pos]))
  {
    ++this->Pos;
  }
  return this->Text.substr(start, this->Pos - start);
}

const char* Cursor::Bytes(size_t count)
{
  if (count > this->Remaining())
  {
    return nullptr;
  }
  const char* bytes = this->Text.data() + this->Pos;
  this->Pos += count;
  return bytes;
}

int TypeFromName(std::string_view name)
{
  static const struct
  {
    const char* Name;
    int Type;
  } types[] = { { "bit", VTK_BIT }, { "char", VTK_CHAR }, { "signed_char", VTK_SIGNED_CHAR },
    { "unsigned_char", VTK_UNSIGNED_CHAR }, { "short", VTK_SHORT }, { "unsigned_short", VTK_UNSIGNED_SHORT },
    { "int", VTK_INT }, { "unsigned_int", VTK_UNSIGNED_INT }, { "long", VTK_LONG },
    { "unsigned_long", VTK_UNSIGNED_LONG }, { "vtktypeint64", VTK_TYPE_INT64 },
    { "vtktypeuint64", VTK_TYPE_UINT64 }, { "float", VTK_FLOAT }, { "double", VTK_DOUBLE },
    { "vtkidtype", VTK_ID_TYPE }, { "string", VTK_STRING }, { "utf8_string", VTK_STRING } };
  for (const auto& type : types)
  {
    if (Is(name, type.Name))
    {
      return type.Type;
    }
  }
  return -1;
}

size_t CheckFits(const Cursor& cursor, const Block& block, long long tuples, long long components, int type)
{
  const unsigned long long remaining = cursor.Remaining();
  const unsigned long long tupleCount = static_cast<unsigned long long>(tuples);
  if (tuples < 0 || components < 0)
  {
    cursor.Fail(block.Keyword + ": negative count");
  }
  // At least a byte per value (strings and ASCII values; bits are counted as bytes too), exactly the size of
  // the values in binary: compared by division, so no product overflows.
  const unsigned long long perValue = cursor.Binary ? std::max<unsigned long long>(BinarySize(type), 1) : 1;
  const unsigned long long perTuple = static_cast<unsigned long long>(components) * perValue;
  if (components == 0 || tupleCount <= remaining / perTuple)
  {
    return static_cast<size_t>(tupleCount * static_cast<unsigned long long>(components));
  }
  if (tupleCount > cursor.Size() / static_cast<unsigned long long>(components))
  {
    cursor.Fail(block.Keyword + " needs more values than the file's " + std::to_string(cursor.Size()) +
      " bytes can hold (truncated file, or wrong counts)");
  }
  if (cursor.Binary)
  {
    cursor.Fail(block.Keyword + " needs " + std::to_string(tupleCount * perTuple) + " bytes of binary data, but " +
      std::to_string(remaining) + " remain after this line (truncated file, or wrong counts)");
  }
  cursor.Fail(block.Keyword + " needs more values than the " + std::to_string(remaining) +
    " bytes after this line can hold (truncated file, or wrong counts)");
}

vtkSmartPointer<vtkAbstractArray> ReadArray(
  Cursor& cursor, const Block& block, int type, long long tuples, int components, const std::string& name)
{
  const size_t count = CheckFits(cursor, block, tuples, components, type);
  vtkSmartPointer<vtkAbstractArray> array;
  if (type == VTK_BIT)
  {
    array = ReadBits(cursor, block, count);
  }
  else if (type == VTK_STRING)
  {
    array = ReadStrings(cursor, block, count);
  }
  else
  {
    vtkSmartPointer<vtkDataArray> data = vtk::TakeSmartPointer(vtkDataArray::CreateDataArray(type));
    data->SetNumberOfComponents(components);
    data->SetNumberOfTuples(static_cast<vtkIdType>(tuples));
    void* values = data->GetVoidPointer(0);
    if (type == VTK_ID_TYPE)
    {
      ReadIdValues(cursor, block, static_cast<vtkIdType*>(values), count);
    }
    else
    {
      switch (type)
      {
        vtkTemplateMacro(ReadValues(cursor, block, static_cast<VTK_TT*>(values), count));
      }
    }
    array = data;
  }
  array->SetNumberOfComponents(components);
  if (!name.empty())
  {
    array->SetName(name.c_str());
  }
  return array;
}

vtkSmartPointer<vtkIdTypeArray> ReadIds(Cursor& cursor, const Block& block, int type, long long count)
{
  if (type < 0 || type == VTK_FLOAT || type == VTK_DOUBLE || type == VTK_BIT || type == VTK_STRING)
  {
    cursor.Fail(block.Keyword + ": point ids and offsets must have an integer type");
  }
  auto ids = vtkSmartPointer<vtkIdTypeArray>::New();
  const size_t n = CheckFits(cursor, block, count, 1, type);
  ids->SetNumberOfValues(static_cast<vtkIdType>(n));
  vtkIdType* out = ids->GetPointer(0);
  if (!cursor.Binary)
  {
    ReadASCII(cursor, block, out, n);
  }
  else if (type == VTK_ID_TYPE || type == VTK_INT)
  {
    ReadIdValues(cursor, block, out, n);
  }
  else
  {
    switch (type)
    {
      vtkTemplateMacro(ReadIdsAs<VTK_TT>(cursor, block, out, n));
    }
  }
  return ids;
}

std::pair<int, int> CellArity(long long type)
{
  static const std::pair<int, int> fixed[][2] = {
    { { VTK_VERTEX, 1 }, { VTK_LINE, 2 } },
    { { VTK_TRIANGLE, 3 }, { VTK_PIXEL, 4 } },
    { { VTK_QUAD, 4 }, { VTK_TETRA, 4 } },
    { { VTK_VOXEL, 8 }, { VTK_HEXAHEDRON, 8 } },
    { { VTK_WEDGE, 6 }, { VTK_PYRAMID, 5 } },
    { { VTK_PENTAGONAL_PRISM, 10 }, { VTK_HEXAGONAL_PRISM, 12 } },
    { { VTK_QUADRATIC_EDGE, 3 }, { VTK_QUADRATIC_TRIANGLE, 6 } },
    { { VTK_QUADRATIC_QUAD, 8 }, { VTK_QUADRATIC_TETRA, 10 } },
    { { VTK_QUADRATIC_HEXAHEDRON, 20 }, { VTK_QUADRATIC_WEDGE, 15 } },
    { { VTK_QUADRATIC_PYRAMID, 13 }, { VTK_BIQUADRATIC_QUAD, 9 } },
    { { VTK_TRIQUADRATIC_HEXAHEDRON, 27 }, { VTK_TRIQUADRATIC_PYRAMID, 19 } },
    { { VTK_QUADRATIC_LINEAR_QUAD, 6 }, { VTK_QUADRATIC_LINEAR_WEDGE, 12 } },
    { { VTK_BIQUADRATIC_QUADRATIC_WEDGE, 18 }, { VTK_BIQUADRATIC_QUADRATIC_HEXAHEDRON, 24 } },
    { { VTK_BIQUADRATIC_TRIANGLE, 7 }, { VTK_CUBIC_LINE, 4 } },
  };
  for (const auto& pair : fixed)
  {
    for (const auto& entry : pair)
    {
      if (entry.first == type)
      {
        return { entry.second, entry.second };
      }
    }
  }
  switch (type)
  {
    case VTK_EMPTY_CELL:
      return { 0, 0 };
    case VTK_POLY_VERTEX:
      return { 1, INT_MAX };
    case VTK_POLY_LINE:
      return { 2, INT_MAX };
    case VTK_TRIANGLE_STRIP:
    case VTK_POLYGON:
      return { 3, INT_MAX };
    case VTK_QUADRATIC_POLYGON:
      return { 6, INT_MAX };
    case VTK_CONVEX_POINT_SET:
      return { 1, INT_MAX };
    default:
      break;
  }
  if (type >= VTK_LAGRANGE_CURVE && type <= VTK_BEZIER_PYRAMID)
  {
    return { 1, INT_MAX };
  }
  return { -1, -1 };
}

long long ParseCount(const Cursor& cursor, std::string_view token, const std::string& what)
{
  long long value = 0;
  if (!ParseInteger(token, value) || value < 0)
  {
    cursor.Fail(what + " " + Quote(token) + " is not a count (a non-negative integer)");
  }
  return value;
}

void SkipMetadata(Cursor& cursor)
{
  const size_t start = cursor.Position();
  std::vector<std::string_view> words;
  if (!cursor.NextLine(words) || words.empty() || !Is(words[0], "metadata"))
  {
    cursor.Seek(start);
    return;
  }
  // As VTK's reader: everything up to the next blank line (or the end) belongs to the block.
  std::string_view line;
  while (cursor.RawLine(line))
  {
    if (line.find_first_not_of(" \t\r\v\f") == std::string_view::npos)
    {
      return;
    }
  }
}

} // namespace legacy
} // namespace io
} // namespace cm
