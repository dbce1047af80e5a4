#include "vtkStrictOBJReader.h"

#include "cmIOSupport.h"

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkErrorCode.h>
#include <vtkIdTypeArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <algorithm>
#include <charconv>
#include <climits>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

vtkStandardNewMacro(vtkStrictOBJReader);

namespace
{

using ReadError = cm::io::ReadError;

bool IsBlank(char c)
{
  return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
}

// Statements of the OBJ format that carry no surface geometry (texture and normal vertices, grouping, materials,
// smoothing, free-form curves and surfaces, display attributes): skipped.
bool IsIgnoredStatement(std::string_view keyword)
{
  static const char* const ignored[] = { "vt", "vn", "vp", "g", "o", "s", "mg", "usemtl", "mtllib", "cstype",
    "deg", "bmat", "step", "curv", "curv2", "surf", "parm", "trim", "hole", "scrv", "sp", "end", "con", "bevel",
    "c_interp", "d_interp", "lod", "maplib", "usemap", "shadow_obj", "trace_obj", "ctech", "stech", "call",
    "csh" };
  for (const char* name : ignored)
  {
    if (keyword == name)
    {
      return true;
    }
  }
  return false;
}

// Element lists in the layout of vtkCellArray (offsets, connectivity).
struct CellLists
{
  std::vector<vtkIdType> Offsets{ 0 };
  std::vector<vtkIdType> Connectivity;

  vtkIdType Size() const { return static_cast<vtkIdType>(this->Offsets.size()) - 1; }

  vtkSmartPointer<vtkCellArray> Make() const
  {
    auto offsets = vtkSmartPointer<vtkIdTypeArray>::New();
    offsets->SetNumberOfValues(static_cast<vtkIdType>(this->Offsets.size()));
    std::copy(this->Offsets.begin(), this->Offsets.end(), offsets->GetPointer(0));
    auto connectivity = vtkSmartPointer<vtkIdTypeArray>::New();
    connectivity->SetNumberOfValues(static_cast<vtkIdType>(this->Connectivity.size()));
    std::copy(this->Connectivity.begin(), this->Connectivity.end(), connectivity->GetPointer(0));
    auto cells = vtkSmartPointer<vtkCellArray>::New();
    cells->SetData(offsets, connectivity);
    return cells;
  }
};

class OBJParser
{
public:
  OBJParser(const std::string& fileName, std::string_view text)
    : FileName(fileName)
    , Text(text)
  {
  }

  [[noreturn]] void Fail(const std::string& message)
  {
    throw ReadError{ vtkErrorCode::FileFormatError,
      this->FileName + " line " + std::to_string(this->LineNumber) + ": " + message };
  }

  void Parse()
  {
    const char* p = this->Text.data();
    const char* const end = p + this->Text.size();
    // Reserve once for the largest possible counts (every line a vertex, or a triangle): no regrowth copies.
    size_t lines = 1;
    for (const char* q = p; (q = static_cast<const char*>(std::memchr(q, '\n', static_cast<size_t>(end - q))));
         ++q)
    {
      ++lines;
    }
    this->Coordinates.reserve(3 * std::min(lines, this->Text.size() / 6 + 1));
    this->Polys.Offsets.reserve(std::min(lines, this->Text.size() / 6 + 1) + 1);
    this->Polys.Connectivity.reserve(3 * std::min(lines, this->Text.size() / 6 + 1));
    while (p < end)
    {
      const char* newline = static_cast<const char*>(std::memchr(p, '\n', static_cast<size_t>(end - p)));
      const char* lineEnd = newline ? newline : end;
      ++this->LineNumber;
      this->ParseLine(p, lineEnd);
      p = newline ? newline + 1 : end;
    }
    if (this->NumberOfVertices() == 0)
    {
      throw ReadError{ vtkErrorCode::FileFormatError,
        this->FileName + ": the file contains no vertices ('v x y z' lines); it is empty or not an OBJ file" };
    }
    if (this->LargestIndex > this->NumberOfVertices())
    {
      this->LineNumber = this->LargestIndexLine;
      this->Fail(std::string(this->LargestIndexWhat) + " corner " + cm::io::Quote(this->LargestIndexToken) +
        " refers to vertex " + std::to_string(this->LargestIndex) + ", but the file has " +
        std::to_string(this->NumberOfVertices()) + (this->NumberOfVertices() == 1 ? " vertex" : " vertices"));
    }
  }

  long long NumberOfVertices() const { return static_cast<long long>(this->Coordinates.size() / 3); }

  std::vector<double> Coordinates;
  CellLists Polys, Lines, Verts;

private:
  // Splits [p, end) into the tokens of one line (up to a '#' comment).
  void Tokenize(const char* p, const char* end)
  {
    this->Tokens.clear();
    while (p < end)
    {
      while (p < end && IsBlank(*p))
      {
        ++p;
      }
      if (p == end || *p == '#')
      {
        return;
      }
      const char* start = p;
      while (p < end && !IsBlank(*p) && *p != '#')
      {
        ++p;
      }
      this->Tokens.emplace_back(start, static_cast<size_t>(p - start));
    }
  }

  void ParseLine(const char* p, const char* end)
  {
    this->Tokenize(p, end);
    if (this->Tokens.empty())
    {
      return;
    }
    const std::string_view keyword = this->Tokens.front();
    if (keyword == "v")
    {
      this->ParseVertex();
    }
    else if (keyword == "f" || keyword == "fo")
    {
      this->ParseElement(this->Polys, "face", 3);
    }
    else if (keyword == "l")
    {
      this->ParseElement(this->Lines, "line", 2);
    }
    else if (keyword == "p")
    {
      this->ParseElement(this->Verts, "point", 1);
    }
    else if (!IsIgnoredStatement(keyword))
    {
      this->Fail(cm::io::Quote(keyword) + " is not an OBJ statement");
    }
  }

  void ParseVertex()
  {
    const size_t values = this->Tokens.size() - 1;
    if (values < 3)
    {
      this->Fail("vertex " + std::to_string(this->NumberOfVertices() + 1) + ": expected 3 coordinates, found " +
        std::to_string(values));
    }
    if (values > 7)
    {
      this->Fail("vertex " + std::to_string(this->NumberOfVertices() + 1) + ": expected at most 7 values " +
        "(x y z [w] or x y z r g b), found " + std::to_string(values));
    }
    double p[3];
    for (size_t k = 0; k < values; ++k)
    {
      double value = 0.0;
      const cm::io::NumberStatus status = cm::io::ParseCoordinate(this->Tokens[k + 1], value);
      if (status != cm::io::NumberStatus::Ok)
      {
        this->Fail(std::string(k < 3 ? "coordinate " : "value ") + cm::io::Quote(this->Tokens[k + 1]) +
          " of vertex " + std::to_string(this->NumberOfVertices() + 1) + " " + cm::io::CoordinateProblem(status));
      }
      if (k < 3)
      {
        p[k] = value;
      }
    }
    this->Coordinates.insert(this->Coordinates.end(), p, p + 3);
  }

  // The vertex index of one corner "i", "i/t", "i//n" or "i/t/n", as a 0-based point id.
  vtkIdType Corner(std::string_view token, const char* what)
  {
    const size_t slash = token.find('/');
    const std::string_view vertex = token.substr(0, slash);
    if (slash != std::string_view::npos)
    {
      // Texture and normal indices: integers (possibly empty, as in i//n), at most two of them.
      std::string_view rest = token.substr(slash + 1);
      int parts = 1;
      for (;;)
      {
        const size_t next = rest.find('/');
        const std::string_view part = rest.substr(0, next);
        long long ignored = 0;
        if (!part.empty() && !cm::io::ParseInteger(part, ignored))
        {
          this->Fail(std::string(what) + " corner " + cm::io::Quote(token) +
            " is not of the form i, i/t, i//n or i/t/n with integers");
        }
        if (next == std::string_view::npos)
        {
          break;
        }
        if (++parts > 2)
        {
          this->Fail(std::string(what) + " corner " + cm::io::Quote(token) +
            " is not of the form i, i/t, i//n or i/t/n with integers");
        }
        rest = rest.substr(next + 1);
      }
    }
    long long index = 0;
    if (!cm::io::ParseInteger(vertex, index))
    {
      this->Fail(std::string(what) + " corner " + cm::io::Quote(token) +
        " does not start with an integer vertex index");
    }
    if (index == 0)
    {
      this->Fail(std::string(what) + " corner " + cm::io::Quote(token) +
        ": vertex indices start at 1 (0 is not a valid OBJ index)");
    }
    const long long defined = this->NumberOfVertices();
    if (index < 0)
    {
      // Relative: -1 is the last vertex defined so far.
      if (-index > defined)
      {
        this->Fail(std::string(what) + " corner " + cm::io::Quote(token) + " refers back " +
          std::to_string(-index) + " vertices, but only " + std::to_string(defined) +
          (defined == 1 ? " is" : " are") + " defined before this line");
      }
      return static_cast<vtkIdType>(defined + index);
    }
    if (index > INT_MAX)
    {
      this->Fail(std::string(what) + " corner " + cm::io::Quote(token) + ": vertex index " +
        std::to_string(index) + " is larger than the supported " + std::to_string(INT_MAX));
    }
    // Positive indices may refer to vertices defined later in the file: checked once all are read.
    if (index > this->LargestIndex)
    {
      this->LargestIndex = index;
      this->LargestIndexLine = this->LineNumber;
      this->LargestIndexToken = std::string(token);
      this->LargestIndexWhat = what;
    }
    return static_cast<vtkIdType>(index - 1);
  }

  void ParseElement(CellLists& cells, const char* what, size_t minimum)
  {
    const size_t corners = this->Tokens.size() - 1;
    if (corners < minimum)
    {
      this->Fail(std::string("a ") + what + " needs at least " + std::to_string(minimum) +
        (minimum == 1 ? " vertex" : " vertices") + ", found " + std::to_string(corners));
    }
    for (size_t k = 1; k < this->Tokens.size(); ++k)
    {
      cells.Connectivity.push_back(this->Corner(this->Tokens[k], what));
    }
    cells.Offsets.push_back(static_cast<vtkIdType>(cells.Connectivity.size()));
  }

  std::string FileName;
  std::string_view Text;
  long long LineNumber = 0;
  std::vector<std::string_view> Tokens;
  long long LargestIndex = 0;
  long long LargestIndexLine = 0;
  std::string LargestIndexToken;
  const char* LargestIndexWhat = "face";
};

} // namespace

vtkStrictOBJReader::vtkStrictOBJReader()
{
  this->SetNumberOfInputPorts(0);
}

vtkStrictOBJReader::~vtkStrictOBJReader() = default;

int vtkStrictOBJReader::RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  this->LastError.clear();
  this->SetErrorCode(vtkErrorCode::NoError);
  const std::string fileName = this->FileName ? this->FileName : "";
  const auto failure = cm::io::ReadCatchingErrors(output, fileName, [&] {
    const std::string text = cm::io::ReadWholeFile(this->FileName);
    OBJParser parser(fileName, text);
    parser.Parse();

    output->Initialize();
    output->SetPoints(cm::io::PointsFromCoordinates(parser.Coordinates));
    if (parser.Verts.Size() > 0)
    {
      output->SetVerts(parser.Verts.Make());
    }
    if (parser.Lines.Size() > 0)
    {
      output->SetLines(parser.Lines.Make());
    }
    if (parser.Polys.Size() > 0)
    {
      output->SetPolys(parser.Polys.Make());
    }
  });
  if (failure)
  {
    this->LastError = failure->Message;
    this->SetErrorCode(failure->Code);
    vtkErrorMacro(<< this->LastError);
    return 0;
  }
  return 1;
}

void vtkStrictOBJReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "LastError: " << (this->LastError.empty() ? "(none)" : this->LastError) << "\n";
}
