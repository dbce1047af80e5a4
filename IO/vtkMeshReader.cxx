#include "vtkMeshReader.h"

#include "cmIOSupport.h"
#include "vtkGuMeshReader.h"
#include "vtkOFFReader.h"
#include "vtkStrictLegacyReader.h"
#include "vtkStrictOBJReader.h"
#include "vtkStrictPLYReader.h"

#include <vtkDataObject.h>
#include <vtkDataObjectTypes.h>
#include <vtkDataSet.h>
#include <vtkDemandDrivenPipeline.h>
#include <vtkErrorCode.h>
#include <vtkExecutive.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkSTLReader.h>
#include <vtkSmartPointer.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <string>

vtkStandardNewMacro(vtkMeshReader);

namespace
{

enum class Format
{
  Unknown,
  VTP,
  VTU,
  LegacyVTK,
  STL,
  OBJ,
  PLY,
  OFF,
  GuM,
};

Format FormatOf(const std::string& fileName)
{
  const std::string ext = cm::io::LowerExtension(fileName);
  if (ext == ".vtp")
  {
    return Format::VTP;
  }
  if (ext == ".vtu")
  {
    return Format::VTU;
  }
  if (ext == ".vtk")
  {
    return Format::LegacyVTK;
  }
  if (ext == ".stl")
  {
    return Format::STL;
  }
  if (ext == ".obj")
  {
    return Format::OBJ;
  }
  if (ext == ".ply")
  {
    return Format::PLY;
  }
  if (ext == ".off")
  {
    return Format::OFF;
  }
  if (ext == ".m")
  {
    return Format::GuM;
  }
  return Format::Unknown;
}

std::string CannotRead(const std::string& fileName, const std::string& reason)
{
  return "cannot read '" + fileName + "': " + reason;
}

} // namespace

vtkMeshReader::vtkMeshReader()
  : FileName(nullptr)
{
  this->SetNumberOfInputPorts(0);
  this->SetNumberOfOutputPorts(1);
}

vtkMeshReader::~vtkMeshReader()
{
  this->SetFileName(nullptr);
}

const char* vtkMeshReader::GetSupportedExtensions()
{
  return ".vtp .vtu .vtk .stl .obj .ply .off .m";
}

bool vtkMeshReader::IsSupportedFileName(const char* fileName)
{
  return fileName && FormatOf(fileName) != Format::Unknown;
}

vtkDataObject* vtkMeshReader::GetOutput()
{
  return this->GetOutputDataObject(0);
}

int vtkMeshReader::FillOutputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), "vtkDataObject");
  return 1;
}

vtkTypeBool vtkMeshReader::ProcessRequest(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  if (request->Has(vtkDemandDrivenPipeline::REQUEST_DATA_OBJECT()))
  {
    return this->RequestDataObject(request, inputVector, outputVector);
  }
  if (request->Has(vtkDemandDrivenPipeline::REQUEST_DATA()))
  {
    return this->RequestData(request, inputVector, outputVector);
  }
  return this->Superclass::ProcessRequest(request, inputVector, outputVector);
}

void vtkMeshReader::Fail(unsigned long code, const std::string& message)
{
  this->LastError = message;
  this->SetErrorCode(code == vtkErrorCode::NoError ? vtkErrorCode::UnknownError : code);
  vtkErrorMacro(<< message);
}

int vtkMeshReader::DetermineOutputType(std::string& error, unsigned long& code)
{
  const std::string fileName = this->FileName ? this->FileName : "";
  if (fileName.empty())
  {
    code = vtkErrorCode::NoFileNameError;
    error = "no file name given (call SetFileName)";
    return -1;
  }
  const Format format = FormatOf(fileName);
  if (format == Format::Unknown)
  {
    const std::string ext = cm::io::LowerExtension(fileName);
    code = vtkErrorCode::UnrecognizedFileTypeError;
    error = CannotRead(fileName,
      (ext.empty() ? std::string("the file name has no extension") : "unknown extension '" + ext + "'") +
        " (supported: " + GetSupportedExtensions() + ")");
    return -1;
  }
  if (!cm::io::CheckReadableFile(fileName, error))
  {
    code = vtkErrorCode::FileNotFoundError;
    return -1;
  }
  if ((format == Format::STL && !cm::io::CheckBinarySTLSize(fileName, error)) ||
    ((format == Format::VTP || format == Format::VTU) && !cm::io::CheckXMLCounts(fileName, error)))
  {
    code = vtkErrorCode::PrematureEndOfFileError;
    return -1;
  }
  switch (format)
  {
    case Format::VTU:
      return VTK_UNSTRUCTURED_GRID;
    case Format::LegacyVTK:
      // The header's DATASET line; the strict reader checks the rest of the file when it reads it.
      return vtkStrictLegacyReader::ReadDataSetType(fileName, error, code);
    default:
      return VTK_POLY_DATA;
  }
}

int vtkMeshReader::RequestDataObject(vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  this->LastError.clear();
  this->SetErrorCode(vtkErrorCode::NoError);
  this->PendingErrorCode = vtkErrorCode::NoError;

  std::string error;
  unsigned long code = vtkErrorCode::NoError;
  int type = this->DetermineOutputType(error, code);
  if (type < 0)
  {
    // Report now, and give the pipeline an empty polydata; RequestData then fails with the same message.
    this->Fail(code, error);
    this->PendingErrorCode = this->GetErrorCode();
    type = VTK_POLY_DATA;
  }
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkDataObject* current = outInfo->Get(vtkDataObject::DATA_OBJECT());
  if (!current || current->GetDataObjectType() != type)
  {
    vtkSmartPointer<vtkDataObject> output = vtk::TakeSmartPointer(vtkDataObjectTypes::NewDataObject(type));
    if (!output)
    {
      this->Fail(vtkErrorCode::UnknownError, "cannot create an output of type " + std::to_string(type));
      return 0;
    }
    outInfo->Set(vtkDataObject::DATA_OBJECT(), output);
  }
  return 1;
}

int vtkMeshReader::RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkDataObject* output = vtkDataObject::GetData(outputVector, 0);
  if (!output)
  {
    this->Fail(vtkErrorCode::UnknownError, "the pipeline provided no output object");
    return 0;
  }
  if (this->PendingErrorCode != vtkErrorCode::NoError)
  {
    // Already reported in RequestDataObject.
    output->Initialize();
    this->SetErrorCode(this->PendingErrorCode);
    return 0;
  }
  this->LastError.clear();
  this->SetErrorCode(vtkErrorCode::NoError);

  const std::string fileName = this->FileName ? this->FileName : "";
  const Format format = FormatOf(fileName);
  vtkNew<cm::io::ErrorCollector> collector;
  vtkSmartPointer<vtkAlgorithm> reader;
  switch (format)
  {
    case Format::VTP:
    case Format::VTU:
    {
      vtkSmartPointer<vtkXMLReader> xml;
      if (format == Format::VTP)
      {
        xml = vtkSmartPointer<vtkXMLPolyDataReader>::New();
      }
      else
      {
        xml = vtkSmartPointer<vtkXMLUnstructuredGridReader>::New();
      }
      xml->SetFileName(fileName.c_str());
      xml->SetReaderErrorObserver(collector);
      xml->SetParserErrorObserver(collector);
      reader = xml;
      break;
    }
    case Format::LegacyVTK:
    {
      auto legacy = vtkSmartPointer<vtkStrictLegacyReader>::New();
      legacy->SetFileName(fileName.c_str());
      reader = legacy;
      break;
    }
    case Format::STL:
    case Format::OBJ:
    case Format::PLY:
    case Format::OFF:
    case Format::GuM:
    {
      vtkSmartPointer<vtkAbstractPolyDataReader> polyReader;
      switch (format)
      {
        case Format::STL:
          polyReader = vtkSmartPointer<vtkSTLReader>::New();
          break;
        case Format::OBJ:
          polyReader = vtkSmartPointer<vtkStrictOBJReader>::New();
          break;
        case Format::PLY:
          polyReader = vtkSmartPointer<vtkStrictPLYReader>::New();
          break;
        case Format::OFF:
          polyReader = vtkSmartPointer<vtkOFFReader>::New();
          break;
        default:
          polyReader = vtkSmartPointer<vtkGuMeshReader>::New();
          break;
      }
      polyReader->SetFileName(fileName.c_str());
      reader = polyReader;
      break;
    }
    case Format::Unknown:
      output->Initialize();
      this->Fail(vtkErrorCode::UnrecognizedFileTypeError,
        CannotRead(fileName, std::string("unknown extension (supported: ") + GetSupportedExtensions() + ")"));
      return 0;
  }
  collector->Watch(reader);
  vtkNew<cm::io::ErrorCollector> executiveNoise; // "Algorithm ... returned failure": reported below instead
  executiveNoise->Watch(reader->GetExecutive());
  reader->Update();

  // Our own readers already name the file and line in their messages.
  std::string ownMessage;
  if (auto* off = vtkOFFReader::SafeDownCast(reader))
  {
    ownMessage = off->GetLastError();
  }
  else if (auto* gu = vtkGuMeshReader::SafeDownCast(reader))
  {
    ownMessage = gu->GetLastError();
  }
  else if (auto* obj = vtkStrictOBJReader::SafeDownCast(reader))
  {
    ownMessage = obj->GetLastError();
  }
  else if (auto* ply = vtkStrictPLYReader::SafeDownCast(reader))
  {
    ownMessage = ply->GetLastError();
  }
  else if (auto* legacy = vtkStrictLegacyReader::SafeDownCast(reader))
  {
    ownMessage = legacy->GetLastError();
  }

  vtkDataObject* result = reader->GetOutputDataObject(0);
  vtkDataSet* dataSet = vtkDataSet::SafeDownCast(result);
  std::string failure;
  unsigned long code = vtkErrorCode::FileFormatError;
  if (!ownMessage.empty())
  {
    failure = ownMessage;
    code = reader->GetErrorCode();
  }
  else if (collector->HasError())
  {
    failure = CannotRead(fileName, collector->FirstError());
    code = reader->GetErrorCode() != vtkErrorCode::NoError ? reader->GetErrorCode() : code;
  }
  else if (reader->GetErrorCode() != vtkErrorCode::NoError)
  {
    code = reader->GetErrorCode();
    failure = CannotRead(fileName, vtkErrorCode::GetStringFromErrorCode(code));
  }
  else if (!result)
  {
    failure = CannotRead(fileName, "the reader produced no output");
  }
  else if (!dataSet)
  {
    failure = CannotRead(fileName, std::string("it holds a ") + result->GetClassName() + ", not a mesh");
  }
  else if (dataSet->GetNumberOfPoints() == 0)
  {
    failure = CannotRead(fileName, "the file contains no points (empty or not a valid " +
        cm::io::LowerExtension(fileName) + " file)");
  }
  else if (result->GetDataObjectType() != output->GetDataObjectType())
  {
    failure = CannotRead(fileName, std::string("the file holds a ") + result->GetClassName() + ", expected a " +
        output->GetClassName() + " (did the file change while it was read?)");
  }
  if (!failure.empty())
  {
    output->Initialize();
    this->Fail(code, failure);
    return 0;
  }
  for (const std::string& warning : collector->GetWarnings())
  {
    vtkWarningMacro(<< "'" << fileName << "': " << warning);
  }
  output->ShallowCopy(result);
  return 1;
}

void vtkMeshReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "LastError: " << (this->LastError.empty() ? "(none)" : this->LastError) << "\n";
}
