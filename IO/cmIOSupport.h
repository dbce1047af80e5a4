// Private helpers of the IO module: file checks, a line-numbered tokenizer for text mesh formats, strict number
// parsing, and an observer that collects the error messages of VTK readers instead of printing them.
#pragma once

#include <vtkCommand.h>
#include <vtkSmartPointer.h>

#include <cstdint>
#include <istream>
#include <fstream>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

class vtkDataObject;
class vtkPoints;
class vtkPolyData;

class vtkObject;

namespace cm
{
namespace io
{

/// Lower-case extension including the dot (".off"), or "" when the file name has none.
std::string LowerExtension(const std::string& path);

/// A reader failure: a vtkErrorCode and the message for the user.
struct ReadError
{
  unsigned long Code;
  std::string Message;
};

/// Runs a strict reader's `read` step: a ReadError it throws, or running out of memory, empties `output` and is
/// returned for the reader to report (its LastError, error code and vtkErrorMacro); nothing on success.
std::optional<ReadError> ReadCatchingErrors(
  vtkDataObject* output, const std::string& fileName, const std::function<void()>& read);

/// A reader's points from x y z triples, kept as doubles.
vtkSmartPointer<vtkPoints> PointsFromCoordinates(const std::vector<double>& xyz);

/// Opens `fileName` for a text reader; throws ReadError (no file name, not found/readable, cannot open).
std::ifstream OpenForReading(const char* fileName);

/// Checks that `path` names an existing regular file that can be opened; otherwise sets `error` to
/// "cannot read 'path': file not found" (or "is a directory", "cannot be opened") and returns false.
bool CheckReadableFile(const std::string& path, std::string& error);

/// The whole content of `fileName`, read in one go for the fast readers; throws ReadError like OpenForReading.
std::string ReadWholeFile(const char* fileName);

/// Guards vtkSTLReader, which allocates for the triangle count of a binary STL header before reading (a 100-byte
/// file declaring 4e9 triangles takes minutes and gigabytes): a file that is binary (any byte in its first 256
/// that is not printable ASCII or a blank, as VTK's detection counts them, or an empty file) must hold its
/// 80-byte header, the count and 50 bytes per declared triangle. Returns false with `error` set otherwise.
bool CheckBinarySTLSize(const std::string& path, std::string& error);

/// Guards VTK's XML readers, which allocate for the counts they read before reading the data: NumberOfPoints,
/// NumberOfCells, NumberOf{Verts,Lines,Strips,Polys}, NumberOfTuples and NumberOfComponents must be at most 256
/// bytes per byte of the file (zlib compression included) and at most 2^31 - 1.
bool CheckXMLCounts(const std::string& path, std::string& error);

/// Size of a regular file in bytes (0 when unknown).
std::uintmax_t FileSize(const std::string& path);

/// `token` quoted for an error message: 'abc', shortened after 40 characters, control bytes as \xNN.
std::string Quote(std::string_view token);

/// Strict, locale-independent parsing: the whole token must be the number.
bool ParseDouble(std::string_view token, double& value);
bool ParseInteger(std::string_view token, long long& value);

/// Result of parsing a coordinate strictly.
enum class NumberStatus
{
  Ok,
  NotANumber, // not a decimal floating-point number (the whole token)
  NotFinite,  // "nan", "inf", "infinity" (any case, any sign)
  Overflow,   // a number whose magnitude exceeds the largest double (e.g. 1e400)
};

/// Parses a finite double with std::from_chars (locale-independent, the whole token, an optional leading '+').
/// Numbers too small for a double (e.g. 1e-400) become 0 with their sign, as IEEE rounding gives.
NumberStatus ParseCoordinate(std::string_view token, double& value);

/// How a coordinate failed, for messages: "coordinate 'nan' of vertex 3 " + CoordinateProblem(status).
std::string CoordinateProblem(NumberStatus status);

/// Reads a text file line by line, drops everything from the first of `stopChars` (comments, attributes) and
/// '\r', splits on blanks and skips lines with no tokens. Line numbers start at 1.
class TokenLines
{
public:
  TokenLines(std::istream& stream, const char* stopChars);

  /// The tokens of the next non-empty line; false at the end of the file.
  bool Next();
  const std::vector<std::string_view>& Tokens() const { return this->Words; }
  /// Number of the line Next() returned last (after the end: the number of lines read + 1).
  long long Line() const { return this->LineNumber; }
  /// Whether the file had any byte at all.
  bool SawAnyBytes() const { return this->AnyBytes; }

private:
  std::istream& Stream;
  std::string StopChars;
  std::string Buffer;
  std::vector<std::string_view> Words;
  long long LineNumber = 0;
  bool AnyBytes = false;
  bool AtEnd = false;
};

/// Collects ErrorEvent and WarningEvent messages of the objects it observes (so they are not printed) and
/// strips VTK's "vtkClass (0x...): " prefix from them.
class ErrorCollector : public vtkCommand
{
public:
  static ErrorCollector* New() { return new ErrorCollector; }
  void Execute(vtkObject* caller, unsigned long eventId, void* callData) override;

  /// Observes `object`'s error and warning events.
  void Watch(vtkObject* object);
  bool HasError() const { return !this->Errors.empty(); }
  const std::vector<std::string>& GetErrors() const { return this->Errors; }
  const std::vector<std::string>& GetWarnings() const { return this->Warnings; }
  /// The first error message, or "".
  std::string FirstError() const { return this->Errors.empty() ? std::string() : this->Errors.front(); }
  void Clear()
  {
    this->Errors.clear();
    this->Warnings.clear();
  }

private:
  std::vector<std::string> Errors;
  std::vector<std::string> Warnings;
};

} // namespace io
} // namespace cm
