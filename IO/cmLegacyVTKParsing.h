// Private helpers of vtkStrictLegacyReader: a cursor over the bytes of a legacy .vtk file (keyword lines, ASCII
// value tokens, big-endian binary blocks) and the strict reading of its typed data arrays.
#pragma once

#include "cmIOSupport.h"

#include <vtkSmartPointer.h>
#include <vtkType.h>

#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

class vtkAbstractArray;
class vtkIdTypeArray;

namespace cm
{
namespace io
{
namespace legacy
{

/// A file's bytes, uninitialised before the read (cm::io::ReadWholeFile's std::string zero-fills first: as long as
/// the read itself for a large binary file).
struct FileBytes
{
  std::unique_ptr<char[]> Data;
  size_t Size = 0;
  std::string_view View() const { return std::string_view(this->Data.get(), this->Size); }
};

/// Reads all of `fileName`; throws ReadError like cm::io::OpenForReading.
FileBytes ReadFileBytes(const std::string& fileName);

/// Case-insensitive comparison of a keyword token with a lower-case name.
bool Is(std::string_view token, const char* lowerName);

/// A legacy name as VTK's writer encodes it ("%20" for a blank), decoded.
std::string DecodeName(std::string_view name);

/// Reading position in the file's bytes. Errors throw ReadError naming the file and a line.
class Cursor
{
public:
  Cursor(const std::string& fileName, std::string_view text);

  /// Fails at the line of the last keyword line (or header line) read, with vtkErrorCode `code` (0: a file
  /// format error).
  [[noreturn]] void Fail(const std::string& message, unsigned long code = 0) const;
  /// Fails at the line holding byte `pos`.
  [[noreturn]] void FailAt(size_t pos, const std::string& message, unsigned long code = 0) const;
  /// Start of the last line NextLine or RawLine returned.
  size_t LastLineStart() const { return this->LineStart; }

  /// The words of the next line that is not blank; false at the end of the file.
  bool NextLine(std::vector<std::string_view>& words);
  /// The next line as it is (possibly empty, without '\r'); false at the end of the file.
  bool RawLine(std::string_view& line);
  /// The next whitespace-separated token, or an empty view at the end of the file.
  std::string_view NextToken();
  /// `count` raw bytes, or nullptr (and no move) when fewer remain.
  const char* Bytes(size_t count);

  size_t Position() const { return this->Pos; }
  void Seek(size_t pos) { this->Pos = pos; }
  size_t Remaining() const { return this->Text.size() - this->Pos; }
  size_t Size() const { return this->Text.size(); }
  /// Position after the last byte that is not whitespace: where a truncated file's messages point.
  size_t ContentEnd() const;
  long long LineOf(size_t pos) const;
  const std::string& FileName() const { return this->Name; }

  bool Binary = false;

private:
  std::string Name;
  std::string_view Text;
  size_t Pos = 0;
  size_t LineStart = 0; // of the last line NextLine or RawLine returned
};

/// What a block of values is, for messages: "POINTS 8" (the keyword line's words), "coordinate" values.
struct Block
{
  std::string Keyword;      // e.g. "POINTS 8" or "SCALARS temperature"
  bool Coordinates = false; // values must be finite (points)
};

/// VTK type of a legacy data type name (case-insensitive): a numeric type, VTK_BIT, VTK_STRING, or -1 for a name
/// this reader does not read (variant, unknown). "vtkIdType" gives VTK_ID_TYPE (4 bytes each in binary files).
int TypeFromName(std::string_view name);

/// Fails unless tuples x components values of `type` fit in the rest of the file (at least a byte per ASCII
/// value, the exact size in binary); returns their number.
size_t CheckFits(const Cursor& cursor, const Block& block, long long tuples, long long components, int type);

/// Reads tuples x components values of `type` (from TypeFromName) into a new array named `name`.
vtkSmartPointer<vtkAbstractArray> ReadArray(
  Cursor& cursor, const Block& block, int type, long long tuples, int components, const std::string& name);

/// Reads `count` integers of an integer `type` (cell lists, offsets) as vtkIdType.
vtkSmartPointer<vtkIdTypeArray> ReadIds(Cursor& cursor, const Block& block, int type, long long count);

/// Points per cell of a VTK cell type: {n, n} for a fixed size, {minimum, INT_MAX}, or {-1, -1} for a type this
/// reader does not know (polyhedra included: their legacy cell lists hold faces).
std::pair<int, int> CellArity(long long type);

/// Parses a count on a keyword line: a non-negative integer, else fails naming `what`.
long long ParseCount(const Cursor& cursor, std::string_view token, const std::string& what);

/// After an array: skips a METADATA block (up to its blank line) if one follows.
void SkipMetadata(Cursor& cursor);

} // namespace legacy
} // namespace io
} // namespace cm
