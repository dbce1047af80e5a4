#include "vtkGuMeshReader.h"

#include "cmIOSupport.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkErrorCode.h>
#include <vtkIdTypeArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <string>
#include <unordered_map>
#include <vector>

vtkStandardNewMacro(vtkGuMeshReader);

namespace
{

using ParseError = cm::io::ReadError;

bool SameWord(std::string_view a, const char* b)
{
  const std::string_view bv(b);
  return a.size() == bv.size() &&
    std::equal(a.begin(), a.end(), bv.begin(), [](char x, char y) {
      return std::tolower(static_cast<unsigned char>(x)) == std::tolower(static_cast<unsigned char>(y));
    });
}

class GuMeshParser
{
public:
  GuMeshParser(const std::string& fileName, std::istream& stream)
    : FileName(fileName)
    , Lines(stream, "#{") // '#' starts a comment, '{' an attribute block
  {
  }

  void Parse(vtkPoints* points, vtkCellArray* polys, vtkIdTypeArray* vertexIds, vtkIdTypeArray* faceIds)
  {
    points->SetDataTypeToDouble();
    // Faces may in principle come before the vertices they use: collect them and resolve the ids at the end.
    std::vector<long long> faceVertexIds;
    std::vector<size_t> faceOffsets{ 0 };
    std::vector<long long> faceLines, faceNumbers;
    std::unordered_map<long long, vtkIdType> pointOfId;
    std::vector<long long> vertexLines;

    while (this->Lines.Next())
    {
      const auto& tokens = this->Lines.Tokens();
      const std::string_view keyword = tokens.front();
      if (SameWord(keyword, "Vertex"))
      {
        if (tokens.size() < 2)
        {
          this->Fail("Vertex record without an id");
        }
        const long long id = this->Id(tokens[1], "vertex id");
        const long long coordinates = static_cast<long long>(tokens.size()) - 2;
        if (coordinates < 3)
        {
          this->Fail("vertex " + std::to_string(id) + ": expected 3 coordinates, found " +
            std::to_string(coordinates));
        }
        if (coordinates > 3)
        {
          this->Fail("vertex " + std::to_string(id) + ": unexpected " + cm::io::Quote(tokens[5]) +
            " after the 3 coordinates (attributes belong in braces {...})");
        }
        double p[3];
        for (int k = 0; k < 3; ++k)
        {
          const cm::io::NumberStatus status = cm::io::ParseCoordinate(tokens[2 + k], p[k]);
          if (status != cm::io::NumberStatus::Ok)
          {
            this->Fail("coordinate " + cm::io::Quote(tokens[2 + k]) + " of vertex " + std::to_string(id) + " " +
              cm::io::CoordinateProblem(status));
          }
        }
        const auto inserted = pointOfId.emplace(id, points->GetNumberOfPoints());
        if (!inserted.second)
        {
          this->Fail("duplicate vertex id " + std::to_string(id) + " (first defined on line " +
            std::to_string(vertexLines[inserted.first->second]) + ")");
        }
        points->InsertNextPoint(p);
        vertexIds->InsertNextValue(static_cast<vtkIdType>(id));
        vertexLines.push_back(this->Lines.Line());
      }
      else if (SameWord(keyword, "Face"))
      {
        if (tokens.size() < 2)
        {
          this->Fail("Face record without an id");
        }
        const long long id = this->Id(tokens[1], "face id");
        const long long corners = static_cast<long long>(tokens.size()) - 2;
        if (corners < 3)
        {
          this->Fail("face " + std::to_string(id) + " has " + std::to_string(corners) + " vert" +
            (corners == 1 ? "ex" : "ices") + " (a face needs at least 3)");
        }
        for (long long k = 0; k < corners; ++k)
        {
          faceVertexIds.push_back(this->Id(tokens[2 + k], "vertex id"));
        }
        faceOffsets.push_back(faceVertexIds.size());
        faceLines.push_back(this->Lines.Line());
        faceNumbers.push_back(id);
      }
      else if (SameWord(keyword, "Edge") || SameWord(keyword, "Corner"))
      {
        continue; // connectivity and corner attributes are not needed
      }
      else
      {
        this->Fail("unknown record " + cm::io::Quote(keyword) + " (expected Vertex, Face, Edge or Corner)");
      }
    }
    if (!this->Lines.SawAnyBytes())
    {
      throw ParseError{ vtkErrorCode::PrematureEndOfFileError,
        this->FileName + ": the file is empty (expected Vertex and Face records)" };
    }
    if (points->GetNumberOfPoints() == 0)
    {
      throw ParseError{ vtkErrorCode::FileFormatError,
        this->FileName + ": no Vertex records found (is this a .m mesh file?)" };
    }

    const size_t numFaces = faceLines.size();
    polys->AllocateExact(static_cast<vtkIdType>(numFaces), static_cast<vtkIdType>(faceVertexIds.size()));
    faceIds->Allocate(static_cast<vtkIdType>(numFaces));
    std::vector<vtkIdType> cell;
    for (size_t f = 0; f < numFaces; ++f)
    {
      cell.clear();
      for (size_t k = faceOffsets[f]; k < faceOffsets[f + 1]; ++k)
      {
        const auto it = pointOfId.find(faceVertexIds[k]);
        if (it == pointOfId.end())
        {
          throw ParseError{ vtkErrorCode::FileFormatError,
            this->FileName + " line " + std::to_string(faceLines[f]) + ": face " + std::to_string(faceNumbers[f]) +
              " refers to unknown vertex id " + std::to_string(faceVertexIds[k]) };
        }
        cell.push_back(it->second);
      }
      polys->InsertNextCell(static_cast<vtkIdType>(cell.size()), cell.data());
      faceIds->InsertNextValue(static_cast<vtkIdType>(faceNumbers[f]));
    }
  }

private:
  [[noreturn]] void Fail(const std::string& message)
  {
    throw ParseError{ vtkErrorCode::FileFormatError,
      this->FileName + " line " + std::to_string(this->Lines.Line()) + ": " + message };
  }

  long long Id(std::string_view token, const char* what)
  {
    long long value = 0;
    if (!cm::io::ParseInteger(token, value))
    {
      this->Fail(std::string(what) + " " + cm::io::Quote(token) + " is not an integer");
    }
    if (value < 0)
    {
      this->Fail(std::string("negative ") + what + " " + std::to_string(value));
    }
    return value;
  }

  std::string FileName;
  cm::io::TokenLines Lines;
};

} // namespace

vtkGuMeshReader::vtkGuMeshReader()
{
  this->SetNumberOfInputPorts(0);
}

vtkGuMeshReader::~vtkGuMeshReader() = default;

int vtkGuMeshReader::RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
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
    auto vertexIds = vtkSmartPointer<vtkIdTypeArray>::New();
    vertexIds->SetName("GuVertexId");
    auto faceIds = vtkSmartPointer<vtkIdTypeArray>::New();
    faceIds->SetName("GuFaceId");
    GuMeshParser parser(fileName, stream);
    parser.Parse(points, polys, vertexIds, faceIds);
    output->Initialize();
    output->SetPoints(points);
    output->SetPolys(polys);
    output->GetPointData()->AddArray(vertexIds);
    output->GetCellData()->AddArray(faceIds);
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

void vtkGuMeshReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "LastError: " << (this->LastError.empty() ? "(none)" : this->LastError) << "\n";
}
