#include "vtkOFFReader.h"

#include "cmIOSupport.h"

#include <vtkCellArray.h>
#include <vtkErrorCode.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <climits>
#include <fstream>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkOFFReader);

namespace
{

using ParseError = cm::io::ReadError;

std::string Plural(long long n, const char* one, const char* many)
{
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

class OFFParser
{
public:
  OFFParser(const std::string& fileName, std::istream& stream)
    : FileName(fileName)
    , Lines(stream, "#")
  {
  }

  [[noreturn]] void Fail(const std::string& message, unsigned long code = vtkErrorCode::FileFormatError)
  {
    throw ParseError{ code, this->FileName + " line " + std::to_string(this->Lines.Line()) + ": " + message };
  }

  [[noreturn]] void FailAtEnd(const std::string& expected)
  {
    this->Fail("unexpected end of file: " + expected, vtkErrorCode::PrematureEndOfFileError);
  }

  void Parse(std::uintmax_t fileSize, vtkPoints* points, vtkCellArray* polys)
  {
    // Header.
    if (!this->Lines.Next())
    {
      if (!this->Lines.SawAnyBytes())
      {
        throw ParseError{ vtkErrorCode::PrematureEndOfFileError,
          this->FileName + ": the file is empty (expected an 'OFF' header)" };
      }
      this->FailAtEnd("expected an 'OFF' header (the file has only comments or blank lines)");
    }
    std::vector<std::string_view> counts = this->Lines.Tokens();
    const std::string_view header = counts.front();
    this->CheckHeader(header);
    counts.erase(counts.begin());
    if (!counts.empty() && counts.front() == "BINARY")
    {
      this->Fail("binary OFF files are not supported (convert the file to ASCII OFF)");
    }

    // Counts: on the header line or on the next line.
    if (counts.empty())
    {
      if (!this->Lines.Next())
      {
        this->FailAtEnd("expected the vertex, face and edge counts after the 'OFF' header");
      }
      counts = this->Lines.Tokens();
    }
    if (counts.size() < 2)
    {
      this->Fail("expected the vertex, face and edge counts, found " + Plural(counts.size(), "value", "values"));
    }
    const long long numVertices = this->Count(counts[0], "vertex");
    const long long numFaces = this->Count(counts[1], "face");
    if (counts.size() > 2)
    {
      this->Count(counts[2], "edge"); // validated, otherwise unused
    }
    // The shortest possible vertex line is "0 0 0\n" (6 bytes), the shortest face line "3 0 1 2\n" (8 bytes).
    const unsigned long long needed = 6ULL * numVertices + 8ULL * numFaces;
    if (needed > 0 && needed - 1 > fileSize)
    {
      this->Fail("the counts (" + Plural(numVertices, "vertex", "vertices") + ", " +
        Plural(numFaces, "face", "faces") + ") need at least " + std::to_string(needed - 1) +
        " bytes but the file has only " + std::to_string(fileSize) +
        "; the file is truncated or the counts are wrong");
    }

    // Vertices.
    points->SetDataTypeToDouble();
    points->Allocate(numVertices);
    for (long long v = 0; v < numVertices; ++v)
    {
      if (!this->Lines.Next())
      {
        this->FailAtEnd("expected " + Plural(numVertices, "vertex", "vertices") + ", found " + std::to_string(v));
      }
      const auto& tokens = this->Lines.Tokens();
      double p[3];
      for (int k = 0; k < 3; ++k)
      {
        if (k >= static_cast<int>(tokens.size()))
        {
          this->Fail("expected 3 coordinates, found " + std::to_string(tokens.size()));
        }
        const cm::io::NumberStatus status = cm::io::ParseCoordinate(tokens[k], p[k]);
        if (status != cm::io::NumberStatus::Ok)
        {
          this->Fail("coordinate " + cm::io::Quote(tokens[k]) + " of vertex " + std::to_string(v) + " " +
            cm::io::CoordinateProblem(status));
        }
      }
      points->InsertNextPoint(p); // any further values (colours, normals, texture coordinates) are ignored
    }

    // Faces.
    polys->AllocateEstimate(numFaces, 3);
    std::vector<vtkIdType> ids;
    for (long long f = 0; f < numFaces; ++f)
    {
      if (!this->Lines.Next())
      {
        this->FailAtEnd("expected " + Plural(numFaces, "face", "faces") + ", found " + std::to_string(f));
      }
      const auto& tokens = this->Lines.Tokens();
      long long n = 0;
      if (!cm::io::ParseInteger(tokens[0], n))
      {
        this->Fail("vertex count " + cm::io::Quote(tokens[0]) + " of face " + std::to_string(f) +
          " is not an integer");
      }
      if (n < 3)
      {
        this->Fail("face " + std::to_string(f) + " has " + Plural(n, "vertex", "vertices") +
          " (a face needs at least 3)");
      }
      const long long given = static_cast<long long>(tokens.size()) - 1;
      if (given < n)
      {
        this->Fail("face " + std::to_string(f) + ": expected " + Plural(n, "vertex index", "vertex indices") +
          ", found " + std::to_string(given));
      }
      ids.resize(static_cast<size_t>(n));
      for (long long k = 0; k < n; ++k)
      {
        long long id = 0;
        if (!cm::io::ParseInteger(tokens[k + 1], id))
        {
          this->Fail("vertex index " + cm::io::Quote(tokens[k + 1]) + " of face " + std::to_string(f) +
            " is not an integer");
        }
        if (id < 0 || id >= numVertices)
        {
          this->Fail("face " + std::to_string(f) + ": vertex index " + std::to_string(id) +
            " is out of range 0.." + std::to_string(numVertices - 1));
        }
        ids[k] = static_cast<vtkIdType>(id);
      }
      polys->InsertNextCell(static_cast<vtkIdType>(n), ids.data()); // face colour values are ignored
    }
  }

private:
  void CheckHeader(std::string_view header)
  {
    // [ST][C][N][4][n]OFF
    const std::string_view suffix = "OFF";
    if (header.size() < suffix.size() || header.substr(header.size() - suffix.size()) != suffix)
    {
      this->Fail("expected an 'OFF' header, found " + cm::io::Quote(header));
    }
    std::string_view prefix = header.substr(0, header.size() - suffix.size());
    auto take = [&prefix](std::string_view part) {
      if (prefix.substr(0, part.size()) == part)
      {
        prefix.remove_prefix(part.size());
        return true;
      }
      return false;
    };
    take("ST");
    take("C");
    take("N");
    const bool fourD = take("4");
    const bool nD = take("n");
    if (!prefix.empty())
    {
      this->Fail("expected an 'OFF' header, found " + cm::io::Quote(header));
    }
    if (fourD || nD)
    {
      this->Fail("the " + std::string(header) + " variant (vertices in 4 or n dimensions) is not supported");
    }
  }

  long long Count(std::string_view token, const char* what)
  {
    long long value = 0;
    if (!cm::io::ParseInteger(token, value))
    {
      this->Fail(std::string(what) + " count " + cm::io::Quote(token) + " is not an integer");
    }
    if (value < 0)
    {
      this->Fail(std::string("negative ") + what + " count " + std::to_string(value));
    }
    if (value > INT_MAX)
    {
      this->Fail(std::string(what) + " count " + std::to_string(value) + " is larger than the supported " +
        std::to_string(INT_MAX));
    }
    return value;
  }

  std::string FileName;
  cm::io::TokenLines Lines;
};

} // namespace

vtkOFFReader::vtkOFFReader()
{
  this->SetNumberOfInputPorts(0);
}

vtkOFFReader::~vtkOFFReader() = default;

int vtkOFFReader::RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  this->LastError.clear();
  this->SetErrorCode(vtkErrorCode::NoError);

  const std::string fileName = this->FileName ? this->FileName : "";
  try
  {
    std::ifstream stream = cm::io::OpenForReading(this->FileName);
    auto points = vtkSmartPointer<vtkPoints>::New();
    auto polys = vtkSmartPointer<vtkCellArray>::New();
    OFFParser parser(fileName, stream);
    parser.Parse(cm::io::FileSize(fileName), points, polys);
    output->Initialize();
    output->SetPoints(points);
    output->SetPolys(polys);
    return 1;
  }
  catch (const ParseError& failure)
  {
    output->Initialize();
    this->LastError = failure.Message;
    this->SetErrorCode(failure.Code);
    vtkErrorMacro(<< failure.Message);
    return 0;
  }
  catch (const std::bad_alloc&)
  {
    output->Initialize();
    this->LastError = fileName + ": out of memory while reading the file";
    this->SetErrorCode(vtkErrorCode::UnknownError);
    vtkErrorMacro(<< this->LastError);
    return 0;
  }
}

void vtkOFFReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "LastError: " << (this->LastError.empty() ? "(none)" : this->LastError) << "\n";
}
