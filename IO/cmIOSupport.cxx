#include "cmIOSupport.h"

#include <vtkDoubleArray.h>
#include <vtkErrorCode.h>

#include <vtkObject.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <system_error>

namespace cm
{
namespace io
{

std::optional<ReadError> ReadCatchingErrors(
  vtkDataObject* output, const std::string& fileName, const std::function<void()>& read)
{
  try
  {
    read();
    return std::nullopt;
  }
  catch (const ReadError& failure)
  {
    output->Initialize();
    return failure;
  }
  catch (const std::bad_alloc&)
  {
    output->Initialize();
    return ReadError{ vtkErrorCode::UnknownError, fileName + ": out of memory while reading the file" };
  }
}

vtkSmartPointer<vtkPoints> PointsFromCoordinates(const std::vector<double>& xyz)
{
  auto coordinates = vtkSmartPointer<vtkDoubleArray>::New();
  coordinates->SetNumberOfComponents(3);
  coordinates->SetNumberOfTuples(static_cast<vtkIdType>(xyz.size() / 3));
  std::copy(xyz.begin(), xyz.end(), coordinates->GetPointer(0));
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetData(coordinates);
  return points;
}

std::ifstream OpenForReading(const char* fileName)
{
  const std::string name = fileName ? fileName : "";
  if (name.empty())
  {
    throw ReadError{ vtkErrorCode::NoFileNameError, "no file name given (call SetFileName)" };
  }
  std::string error;
  if (!CheckReadableFile(name, error))
  {
    throw ReadError{ vtkErrorCode::FileNotFoundError, error };
  }
  std::ifstream stream(name, std::ios::binary);
  if (!stream.is_open())
  {
    throw ReadError{ vtkErrorCode::CannotOpenFileError, "cannot read '" + name + "': cannot open it" };
  }
  return stream;
}

std::string ReadWholeFile(const char* fileName)
{
  std::ifstream stream = OpenForReading(fileName);
  stream.seekg(0, std::ios::end);
  const std::streamoff size = stream.tellg();
  stream.seekg(0, std::ios::beg);
  std::string content;
  if (size > 0)
  {
    content.resize(static_cast<size_t>(size));
    stream.read(&content[0], size);
    content.resize(static_cast<size_t>(stream.gcount()));
  }
  if (stream.bad())
  {
    throw ReadError{ vtkErrorCode::CannotOpenFileError,
      "cannot read '" + std::string(fileName) + "': a read error occurred" };
  }
  return content;
}

bool CheckBinarySTLSize(const std::string& path, std::string& error)
{
  std::ifstream in(path, std::ios::binary);
  unsigned char head[256];
  in.read(reinterpret_cast<char*>(head), sizeof head);
  const std::streamsize got = in.gcount();
  bool binary = got == 0;
  for (std::streamsize i = 0; i < got && !binary; ++i)
  {
    const unsigned char c = head[i];
    binary = !((c >= 0x20 && c < 0x7f) || c == '\n' || c == '\r' || c == '\t');
  }
  if (!binary)
  {
    return true; // ASCII STL: VTK's parser reads it facet by facet
  }
  const std::uintmax_t size = FileSize(path);
  if (size < 84 || got < 84)
  {
    error = "cannot read '" + path + "': a binary STL file needs at least 84 bytes (80-byte header and the "
      "triangle count), the file has " + std::to_string(size);
    return false;
  }
  const std::uint32_t count = static_cast<std::uint32_t>(head[80]) | (static_cast<std::uint32_t>(head[81]) << 8) |
    (static_cast<std::uint32_t>(head[82]) << 16) | (static_cast<std::uint32_t>(head[83]) << 24);
  const unsigned long long needed = 84ULL + 50ULL * count;
  if (needed > size)
  {
    error = "cannot read '" + path + "': the binary STL header declares " + std::to_string(count) +
      " triangles, which need " + std::to_string(needed) + " bytes, but the file has " + std::to_string(size) +
      " (truncated file, or not an STL file)";
    return false;
  }
  return true;
}

bool CheckXMLCounts(const std::string& path, std::string& error)
{
  std::string text;
  try
  {
    text = ReadWholeFile(path.c_str());
  }
  catch (const ReadError& failure)
  {
    error = failure.Message;
    return false;
  }
  // Only the XML markup matters; appended raw data after "<AppendedData" may contain anything.
  const size_t appended = text.find("<AppendedData");
  const std::string_view markup(text.data(), appended == std::string::npos ? text.size() : appended);
  const unsigned long long limit = std::min<unsigned long long>(256ULL * text.size() + 1024, 2147483647ULL);
  static const char* const attributes[] = { "NumberOfPoints", "NumberOfCells", "NumberOfVerts", "NumberOfLines",
    "NumberOfStrips", "NumberOfPolys", "NumberOfTuples", "NumberOfComponents" };
  for (const char* attribute : attributes)
  {
    const std::string key = std::string(attribute) + "=";
    for (size_t at = markup.find(key); at != std::string_view::npos; at = markup.find(key, at + 1))
    {
      size_t i = at + key.size();
      if (i < markup.size() && (markup[i] == '"' || markup[i] == '\''))
      {
        ++i;
      }
      size_t j = i;
      while (j < markup.size() && j - i < 30 && markup[j] != '"' && markup[j] != '\'')
      {
        ++j;
      }
      long long n = 0;
      const std::string_view value = markup.substr(i, j - i);
      if (!ParseInteger(value, n))
      {
        // A run of digits too long for a long long (fuzz finding: NumberOfComponents="3666…6" kept VTK busy
        // for seconds) is a count far too large; anything else the reader reports.
        const size_t digits = value.find_first_not_of("0123456789", value.empty() || value[0] != '+' ? 0 : 1);
        if (!(value.size() >= 19 && (digits == std::string_view::npos || digits >= 19)))
        {
          continue;
        }
        error = "cannot read '" + path + "': " + attribute + "=\"" + std::string(value) +
          "...\" is more than a file of " + std::to_string(text.size()) + " bytes can hold";
        return false;
      }
      if (n < 0 || static_cast<unsigned long long>(n) > limit)
      {
        error = "cannot read '" + path + "': " + attribute + "=\"" + std::to_string(n) + "\" is " +
          (n < 0 ? std::string("negative") : "more than a file of " + std::to_string(text.size()) +
              " bytes can hold (truncated file, or wrong counts)");
        return false;
      }
    }
  }
  return true;
}

std::string LowerExtension(const std::string& path)
{
  const std::string name = std::filesystem::path(path).filename().string();
  const size_t dot = name.rfind('.');
  if (dot == std::string::npos || dot == 0 || dot + 1 == name.size())
  {
    return std::string();
  }
  std::string ext = name.substr(dot);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

bool CheckReadableFile(const std::string& path, std::string& error)
{
  if (path.empty())
  {
    error = "no file name given";
    return false;
  }
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (!std::filesystem::exists(status))
  {
    error = "cannot read '" + path + "': file not found";
    return false;
  }
  if (std::filesystem::is_directory(status))
  {
    error = "cannot read '" + path + "': it is a directory, not a file";
    return false;
  }
  std::ifstream probe(path, std::ios::binary);
  if (!probe.is_open())
  {
    error = "cannot read '" + path + "': the file cannot be opened (permission denied?)";
    return false;
  }
  return true;
}

std::uintmax_t FileSize(const std::string& path)
{
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  return ec ? 0 : size;
}

std::string Quote(std::string_view token)
{
  static const char* hex = "0123456789abcdef";
  std::string out = "'";
  const size_t shown = std::min<size_t>(token.size(), 40);
  for (size_t i = 0; i < shown; ++i)
  {
    const unsigned char c = static_cast<unsigned char>(token[i]);
    if (c < 0x20 || c >= 0x7f)
    {
      out += "\\x";
      out += hex[c >> 4];
      out += hex[c & 15];
    }
    else
    {
      out += static_cast<char>(c);
    }
  }
  if (shown < token.size())
  {
    out += "...";
  }
  return out + "'";
}

bool ParseDouble(std::string_view token, double& value)
{
  if (!token.empty() && token.front() == '+')
  {
    token.remove_prefix(1);
  }
  if (token.empty())
  {
    return false;
  }
  const char* end = token.data() + token.size();
  const auto result = std::from_chars(token.data(), end, value);
  return result.ec == std::errc() && result.ptr == end;
}

NumberStatus ParseCoordinate(std::string_view token, double& value)
{
  if (!token.empty() && token.front() == '+')
  {
    token.remove_prefix(1);
  }
  if (token.empty())
  {
    return NumberStatus::NotANumber;
  }
  const char* end = token.data() + token.size();
  const auto result = std::from_chars(token.data(), end, value, std::chars_format::general);
  if (result.ptr != end || (result.ec != std::errc() && result.ec != std::errc::result_out_of_range))
  {
    return NumberStatus::NotANumber;
  }
  if (result.ec == std::errc::result_out_of_range)
  {
    // Overflow or underflow: from_chars leaves `value` alone, strtod tells which (this path is rare).
    const std::string copy(token);
    const double parsed = std::strtod(copy.c_str(), nullptr);
    if (std::isinf(parsed))
    {
      return NumberStatus::Overflow;
    }
    value = parsed; // 0 or a subnormal
    return NumberStatus::Ok;
  }
  return std::isfinite(value) ? NumberStatus::Ok : NumberStatus::NotFinite;
}

std::string CoordinateProblem(NumberStatus status)
{
  switch (status)
  {
    case NumberStatus::Ok:
      return "is fine";
    case NumberStatus::NotANumber:
      return "is not a number";
    case NumberStatus::NotFinite:
      return "is not finite (NaN or infinity)";
    case NumberStatus::Overflow:
      return "is too large (overflows a double)";
  }
  return "is not a number";
}

bool ParseInteger(std::string_view token, long long& value)
{
  if (!token.empty() && token.front() == '+')
  {
    token.remove_prefix(1);
  }
  if (token.empty())
  {
    return false;
  }
  const char* end = token.data() + token.size();
  const auto result = std::from_chars(token.data(), end, value);
  return result.ec == std::errc() && result.ptr == end;
}

TokenLines::TokenLines(std::istream& stream, const char* stopChars)
  : Stream(stream)
  , StopChars(stopChars ? stopChars : "")
{
}

bool TokenLines::Next()
{
  this->Words.clear();
  while (std::getline(this->Stream, this->Buffer))
  {
    ++this->LineNumber;
    this->AnyBytes = true;
    if (!this->StopChars.empty())
    {
      const size_t stop = this->Buffer.find_first_of(this->StopChars);
      if (stop != std::string::npos)
      {
        this->Buffer.resize(stop);
      }
    }
    const std::string_view line(this->Buffer);
    size_t i = 0;
    while (i < line.size())
    {
      while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i])))
      {
        ++i;
      }
      const size_t start = i;
      while (i < line.size() && !std::isspace(static_cast<unsigned char>(line[i])))
      {
        ++i;
      }
      if (i > start)
      {
        this->Words.push_back(line.substr(start, i - start));
      }
    }
    if (!this->Words.empty())
    {
      return true;
    }
  }
  // End of file: report the position just after the last line.
  if (!this->AtEnd)
  {
    ++this->LineNumber;
    this->AtEnd = true;
  }
  return false;
}

namespace
{

std::string CleanMessage(const char* text)
{
  std::string message = text ? text : "";
  // "ERROR: In file.cxx, line 12\n" header, if the event carries the full text.
  if (message.rfind("ERROR: In ", 0) == 0 || message.rfind("Warning: In ", 0) == 0)
  {
    const size_t newline = message.find('\n');
    message = newline == std::string::npos ? std::string() : message.substr(newline + 1);
  }
  // "vtkClass (0x1234): " object description.
  const size_t open = message.find(" (0x");
  if (open != std::string::npos && open < 80)
  {
    const size_t close = message.find("): ", open);
    if (close != std::string::npos)
    {
      message = message.substr(close + 3);
    }
  }
  while (!message.empty() && std::isspace(static_cast<unsigned char>(message.back())))
  {
    message.pop_back();
  }
  return message;
}

} // namespace

void ErrorCollector::Execute(vtkObject*, unsigned long eventId, void* callData)
{
  const std::string message = CleanMessage(static_cast<const char*>(callData));
  if (eventId == vtkCommand::ErrorEvent)
  {
    this->Errors.push_back(message.empty() ? std::string("unspecified error") : message);
  }
  else if (eventId == vtkCommand::WarningEvent)
  {
    this->Warnings.push_back(message);
  }
}

void ErrorCollector::Watch(vtkObject* object)
{
  if (object)
  {
    object->AddObserver(vtkCommand::ErrorEvent, this);
    object->AddObserver(vtkCommand::WarningEvent, this);
  }
}

} // namespace io
} // namespace cm
