#include "vtkStrictPLYReader.h"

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
#include <climits>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

vtkStandardNewMacro(vtkStrictPLYReader);

namespace
{

using ReadError = cm::io::ReadError;

enum class Type
{
  Int8,
  UInt8,
  Int16,
  UInt16,
  Int32,
  UInt32,
  Float32,
  Float64,
};

bool TypeOf(std::string_view name, Type& type)
{
  struct Entry
  {
    const char* Name;
    Type Value;
  };
  static const Entry entries[] = { { "char", Type::Int8 }, { "int8", Type::Int8 }, { "uchar", Type::UInt8 },
    { "uint8", Type::UInt8 }, { "short", Type::Int16 }, { "int16", Type::Int16 }, { "ushort", Type::UInt16 },
    { "uint16", Type::UInt16 }, { "int", Type::Int32 }, { "int32", Type::Int32 }, { "uint", Type::UInt32 },
    { "uint32", Type::UInt32 }, { "float", Type::Float32 }, { "float32", Type::Float32 },
    { "double", Type::Float64 }, { "float64", Type::Float64 } };
  for (const Entry& e : entries)
  {
    if (name == e.Name)
    {
      type = e.Value;
      return true;
    }
  }
  return false;
}

size_t SizeOf(Type type)
{
  switch (type)
  {
    case Type::Int8:
    case Type::UInt8:
      return 1;
    case Type::Int16:
    case Type::UInt16:
      return 2;
    case Type::Int32:
    case Type::UInt32:
    case Type::Float32:
      return 4;
    case Type::Float64:
      return 8;
  }
  return 1;
}

bool IsFloat(Type type)
{
  return type == Type::Float32 || type == Type::Float64;
}

bool InRange(Type type, long long v)
{
  switch (type)
  {
    case Type::Int8:
      return v >= -128 && v <= 127;
    case Type::UInt8:
      return v >= 0 && v <= 255;
    case Type::Int16:
      return v >= -32768 && v <= 32767;
    case Type::UInt16:
      return v >= 0 && v <= 65535;
    case Type::Int32:
      return v >= INT32_MIN && v <= INT32_MAX;
    case Type::UInt32:
      return v >= 0 && v <= static_cast<long long>(UINT32_MAX);
    default:
      return true;
  }
}

struct Property
{
  std::string Name;
  bool IsList = false;
  Type CountType = Type::UInt8; // lists only
  Type ValueType = Type::Float32;
};

struct Element
{
  std::string Name;
  long long Count = 0;
  long long HeaderLine = 0;
  std::vector<Property> Properties;
};

enum class Format
{
  Ascii,
  BinaryLittleEndian,
  BinaryBigEndian,
};

std::string Plural(long long n, const char* one, const char* many)
{
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

class PLYParser
{
public:
  PLYParser(const std::string& fileName, std::string_view text)
    : FileName(fileName)
    , Text(text)
  {
  }

  void Parse()
  {
    this->ParseHeader();
    this->CheckSizes();
    if (this->FileFormat == Format::Ascii)
    {
      this->ReadAscii();
    }
    else
    {
      this->ReadBinary();
    }
  }

  std::vector<double> Coordinates;
  std::vector<vtkIdType> Offsets{ 0 };
  std::vector<vtkIdType> Connectivity;

private:
  [[noreturn]] void Fail(const std::string& message)
  {
    throw ReadError{ vtkErrorCode::FileFormatError, this->FileName + ": " + message };
  }
  [[noreturn]] void FailAtLine(long long line, const std::string& message)
  {
    throw ReadError{ vtkErrorCode::FileFormatError,
      this->FileName + " line " + std::to_string(line) + ": " + message };
  }
  // Error at the current position of the body: a line (ASCII) or a byte offset (binary).
  [[noreturn]] void FailHere(const std::string& message)
  {
    if (this->FileFormat == Format::Ascii)
    {
      this->FailAtLine(this->Line, message);
    }
    throw ReadError{ vtkErrorCode::FileFormatError,
      this->FileName + " byte " + std::to_string(this->Position) + ": " + message };
  }

  // --- header ---------------------------------------------------------------------------------------------------
  bool NextHeaderLine(std::vector<std::string_view>& words)
  {
    words.clear();
    if (this->Position >= this->Text.size())
    {
      return false;
    }
    const size_t newline = this->Text.find('\n', this->Position);
    const size_t end = newline == std::string_view::npos ? this->Text.size() : newline;
    std::string_view line = this->Text.substr(this->Position, end - this->Position);
    this->Position = newline == std::string_view::npos ? this->Text.size() : newline + 1;
    ++this->Line;
    size_t i = 0;
    while (i < line.size())
    {
      while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r'))
      {
        ++i;
      }
      const size_t start = i;
      while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r')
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

  void ParseHeader()
  {
    std::vector<std::string_view> words;
    if (this->Text.empty())
    {
      this->Fail("the file is empty (expected a 'ply' header)");
    }
    if (!this->NextHeaderLine(words) || words.size() != 1 || words[0] != "ply")
    {
      this->Fail("not a PLY file (the first line is not 'ply')");
    }
    bool haveFormat = false;
    for (;;)
    {
      if (!this->NextHeaderLine(words))
      {
        this->FailAtLine(this->Line + 1, "unexpected end of file in the header (no 'end_header' line)");
      }
      if (words.empty())
      {
        continue;
      }
      const std::string_view keyword = words[0];
      if (keyword == "comment" || keyword == "obj_info")
      {
        continue;
      }
      if (keyword == "end_header")
      {
        break;
      }
      if (keyword == "format")
      {
        if (words.size() != 3 || words[2] != "1.0")
        {
          this->FailAtLine(this->Line, "expected 'format ascii|binary_little_endian|binary_big_endian 1.0'");
        }
        if (words[1] == "ascii")
        {
          this->FileFormat = Format::Ascii;
        }
        else if (words[1] == "binary_little_endian")
        {
          this->FileFormat = Format::BinaryLittleEndian;
        }
        else if (words[1] == "binary_big_endian")
        {
          this->FileFormat = Format::BinaryBigEndian;
        }
        else
        {
          this->FailAtLine(this->Line, "unknown format " + cm::io::Quote(words[1]) +
              " (expected ascii, binary_little_endian or binary_big_endian)");
        }
        haveFormat = true;
      }
      else if (keyword == "element")
      {
        long long count = 0;
        if (words.size() != 3 || !cm::io::ParseInteger(words[2], count))
        {
          this->FailAtLine(this->Line, "expected 'element NAME COUNT'");
        }
        if (count < 0 || count > INT_MAX)
        {
          this->FailAtLine(this->Line, "element " + cm::io::Quote(words[1]) + " has count " +
              std::to_string(count) + " (supported: 0.." + std::to_string(INT_MAX) + ")");
        }
        this->Elements.push_back({ std::string(words[1]), count, this->Line, {} });
      }
      else if (keyword == "property")
      {
        if (this->Elements.empty())
        {
          this->FailAtLine(this->Line, "a property before any element");
        }
        Property property;
        if (words.size() == 5 && words[1] == "list")
        {
          property.IsList = true;
          if (!TypeOf(words[2], property.CountType) || !TypeOf(words[3], property.ValueType))
          {
            this->FailAtLine(this->Line, "unknown type in 'property list " + std::string(words[2]) + " " +
                std::string(words[3]) + "'");
          }
          if (IsFloat(property.CountType))
          {
            this->FailAtLine(this->Line, "the length of list " + cm::io::Quote(words[4]) +
                " must have an integer type, not " + std::string(words[2]));
          }
          property.Name = std::string(words[4]);
        }
        else if (words.size() == 3)
        {
          if (!TypeOf(words[1], property.ValueType))
          {
            this->FailAtLine(this->Line, "unknown property type " + cm::io::Quote(words[1]));
          }
          property.Name = std::string(words[2]);
        }
        else
        {
          this->FailAtLine(this->Line, "expected 'property TYPE NAME' or 'property list COUNTTYPE TYPE NAME'");
        }
        this->Elements.back().Properties.push_back(property);
      }
      else
      {
        this->FailAtLine(this->Line, "unknown header keyword " + cm::io::Quote(keyword));
      }
    }
    if (!haveFormat)
    {
      this->Fail("the header has no 'format' line");
    }
    this->BodyStart = this->Position;

    // The elements we read.
    for (size_t e = 0; e < this->Elements.size(); ++e)
    {
      const Element& element = this->Elements[e];
      if (element.Name == "vertex" && this->VertexElement < 0)
      {
        this->VertexElement = static_cast<int>(e);
        for (const char* axis : { "x", "y", "z" })
        {
          const auto it = std::find_if(element.Properties.begin(), element.Properties.end(),
            [axis](const Property& p) { return p.Name == axis && !p.IsList; });
          if (it == element.Properties.end())
          {
            this->FailAtLine(element.HeaderLine, "the vertex element has no property " + std::string(axis) +
                " (x, y and z are required)");
          }
          this->Axis[axis[0] - 'x'] = static_cast<int>(it - element.Properties.begin());
        }
      }
      else if (element.Name == "face" && this->FaceElement < 0)
      {
        this->FaceElement = static_cast<int>(e);
        for (size_t k = 0; k < element.Properties.size(); ++k)
        {
          const Property& p = element.Properties[k];
          if (p.Name == "vertex_indices" || p.Name == "vertex_index")
          {
            if (!p.IsList || IsFloat(p.ValueType))
            {
              this->FailAtLine(element.HeaderLine, "the face property " + p.Name +
                  " must be a list of integers");
            }
            this->FaceIndices = static_cast<int>(k);
            break;
          }
        }
        if (this->FaceIndices < 0 && element.Count > 0)
        {
          this->FailAtLine(element.HeaderLine, "the face element has no vertex_indices list");
        }
      }
    }
    if (this->VertexElement < 0)
    {
      this->Fail("the header declares no vertex element");
    }
  }

  // Every value needs at least 2 bytes in ASCII (a digit and a separator; the last one 1), its size in binary.
  void CheckSizes()
  {
    const unsigned long long available = this->Text.size() - this->BodyStart;
    unsigned long long needed = 0;
    for (const Element& element : this->Elements)
    {
      unsigned long long perItem = 0;
      for (const Property& p : element.Properties)
      {
        perItem += this->FileFormat == Format::Ascii ? 2 : SizeOf(p.IsList ? p.CountType : p.ValueType);
      }
      needed += perItem * static_cast<unsigned long long>(element.Count);
    }
    if (this->FileFormat == Format::Ascii && needed > 0)
    {
      needed -= 1;
    }
    if (needed > available)
    {
      const long long vertices = this->Elements[this->VertexElement].Count;
      const long long faces = this->FaceElement >= 0 ? this->Elements[this->FaceElement].Count : 0;
      this->Fail("the header declares " + Plural(vertices, "vertex", "vertices") + ", " +
        Plural(faces, "face", "faces") + "; their values need at least " + std::to_string(needed) +
        " bytes but the file has " + std::to_string(available) +
        " bytes after the header (truncated file, or wrong counts)");
    }
  }

  void ReserveOutput()
  {
    this->Coordinates.reserve(3 * static_cast<size_t>(this->Elements[this->VertexElement].Count));
    if (this->FaceElement >= 0)
    {
      this->Offsets.reserve(static_cast<size_t>(this->Elements[this->FaceElement].Count) + 1);
    }
  }

  // The values of one element instance go through these (scalar values and list items alike).
  void Store(const Element& element, int e, size_t property, long long item, double value, long long instance)
  {
    if (e == this->VertexElement)
    {
      for (int axis = 0; axis < 3; ++axis)
      {
        if (this->Axis[axis] == static_cast<int>(property))
        {
          if (!std::isfinite(value))
          {
            this->FailHere("coordinate " + std::string(1, static_cast<char>('x' + axis)) + " of vertex " +
              std::to_string(instance) + " is not finite (NaN or infinity)");
          }
          this->Point[axis] = value;
        }
      }
    }
    else if (e == this->FaceElement && static_cast<int>(property) == this->FaceIndices && item >= 0)
    {
      const long long vertices = this->Elements[this->VertexElement].Count;
      const long long id = static_cast<long long>(value);
      if (id < 0 || id >= vertices)
      {
        this->FailHere("face " + std::to_string(instance) + ": vertex index " + std::to_string(id) +
          " is out of range 0.." + std::to_string(vertices - 1));
      }
      this->Connectivity.push_back(static_cast<vtkIdType>(id));
    }
    (void)element;
  }

  void ListLength(int e, size_t property, long long length, long long instance)
  {
    if (e == this->FaceElement && static_cast<int>(property) == this->FaceIndices && length < 3)
    {
      this->FailHere("face " + std::to_string(instance) + " has " + Plural(length, "vertex", "vertices") +
        " (a face needs at least 3)");
    }
  }

  void EndInstance(int e)
  {
    if (e == this->VertexElement)
    {
      this->Coordinates.insert(this->Coordinates.end(), this->Point, this->Point + 3);
    }
    else if (e == this->FaceElement)
    {
      this->Offsets.push_back(static_cast<vtkIdType>(this->Connectivity.size()));
    }
  }

  // --- ASCII body -------------------------------------------------------------------------------------------------
  std::string_view NextToken(const char* what)
  {
    const size_t size = this->Text.size();
    while (this->Position < size)
    {
      const char c = this->Text[this->Position];
      if (c == '\n')
      {
        ++this->Line;
      }
      else if (!(c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'))
      {
        break;
      }
      ++this->Position;
    }
    if (this->Position >= size)
    {
      this->FailHere(std::string("unexpected end of file: expected ") + what);
    }
    const size_t start = this->Position;
    while (this->Position < size)
    {
      const char c = this->Text[this->Position];
      if (c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f')
      {
        break;
      }
      ++this->Position;
    }
    return this->Text.substr(start, this->Position - start);
  }

  double AsciiValue(Type type, const Element& element, const std::string& name, long long instance)
  {
    const std::string what = "property " + name + " of " + element.Name + " " + std::to_string(instance);
    const std::string_view token = this->NextToken(what.c_str());
    if (IsFloat(type))
    {
      double value = 0.0;
      const cm::io::NumberStatus status = cm::io::ParseCoordinate(token, value);
      if (status != cm::io::NumberStatus::Ok)
      {
        this->FailHere(what + ": " + cm::io::Quote(token) + " " + cm::io::CoordinateProblem(status));
      }
      return value;
    }
    long long value = 0;
    if (!cm::io::ParseInteger(token, value) || !InRange(type, value))
    {
      this->FailHere(what + ": " + cm::io::Quote(token) + " is not an integer of the declared type");
    }
    return static_cast<double>(value);
  }

  void ReadAscii()
  {
    this->ReserveOutput();
    this->Position = this->BodyStart;
    ++this->Line; // the first line after end_header
    for (size_t e = 0; e < this->Elements.size(); ++e)
    {
      const Element& element = this->Elements[e];
      for (long long i = 0; i < element.Count; ++i)
      {
        for (size_t k = 0; k < element.Properties.size(); ++k)
        {
          const Property& p = element.Properties[k];
          if (!p.IsList)
          {
            this->Store(element, static_cast<int>(e), k, -1, this->AsciiValue(p.ValueType, element, p.Name, i), i);
            continue;
          }
          const long long length =
            static_cast<long long>(this->AsciiValue(p.CountType, element, p.Name + " (list length)", i));
          if (length < 0)
          {
            this->FailHere("list " + p.Name + " of " + element.Name + " " + std::to_string(i) +
              " has negative length " + std::to_string(length));
          }
          if (static_cast<unsigned long long>(length) > (this->Text.size() - this->Position + 1) / 2)
          {
            this->FailHere("list " + p.Name + " of " + element.Name + " " + std::to_string(i) + " has " +
              std::to_string(length) + " values, more than the rest of the file can hold");
          }
          this->ListLength(static_cast<int>(e), k, length, i);
          for (long long j = 0; j < length; ++j)
          {
            this->Store(element, static_cast<int>(e), k, j, this->AsciiValue(p.ValueType, element, p.Name, i), i);
          }
        }
        this->EndInstance(static_cast<int>(e));
      }
    }
  }

  // --- binary body ------------------------------------------------------------------------------------------------
  double BinaryValue(Type type, const Element& element, const std::string& name, long long instance)
  {
    const size_t size = SizeOf(type);
    if (this->Position + size > this->Text.size())
    {
      this->FailHere("unexpected end of file in property " + name + " of " + element.Name + " " +
        std::to_string(instance));
    }
    unsigned char bytes[8];
    std::memcpy(bytes, this->Text.data() + this->Position, size);
    this->Position += size;
    const bool little = this->FileFormat == Format::BinaryLittleEndian;
    const uint16_t probe = 1;
    const bool hostLittle = *reinterpret_cast<const unsigned char*>(&probe) == 1;
    if (little != hostLittle)
    {
      std::reverse(bytes, bytes + size);
    }
    switch (type)
    {
      case Type::Int8:
      {
        int8_t v;
        std::memcpy(&v, bytes, 1);
        return v;
      }
      case Type::UInt8:
        return bytes[0];
      case Type::Int16:
      {
        int16_t v;
        std::memcpy(&v, bytes, 2);
        return v;
      }
      case Type::UInt16:
      {
        uint16_t v;
        std::memcpy(&v, bytes, 2);
        return v;
      }
      case Type::Int32:
      {
        int32_t v;
        std::memcpy(&v, bytes, 4);
        return v;
      }
      case Type::UInt32:
      {
        uint32_t v;
        std::memcpy(&v, bytes, 4);
        return v;
      }
      case Type::Float32:
      {
        float v;
        std::memcpy(&v, bytes, 4);
        return v;
      }
      case Type::Float64:
      {
        double v;
        std::memcpy(&v, bytes, 8);
        return v;
      }
    }
    return 0.0;
  }

  void ReadBinary()
  {
    this->ReserveOutput();
    this->Position = this->BodyStart;
    for (size_t e = 0; e < this->Elements.size(); ++e)
    {
      const Element& element = this->Elements[e];
      for (long long i = 0; i < element.Count; ++i)
      {
        for (size_t k = 0; k < element.Properties.size(); ++k)
        {
          const Property& p = element.Properties[k];
          if (!p.IsList)
          {
            this->Store(element, static_cast<int>(e), k, -1, this->BinaryValue(p.ValueType, element, p.Name, i), i);
            continue;
          }
          const double rawLength = this->BinaryValue(p.CountType, element, p.Name + " (list length)", i);
          const long long length = static_cast<long long>(rawLength);
          if (length < 0)
          {
            this->FailHere("list " + p.Name + " of " + element.Name + " " + std::to_string(i) +
              " has negative length " + std::to_string(length));
          }
          if (static_cast<unsigned long long>(length) * SizeOf(p.ValueType) > this->Text.size() - this->Position)
          {
            this->FailHere("list " + p.Name + " of " + element.Name + " " + std::to_string(i) + " has " +
              std::to_string(length) + " values, more than the rest of the file holds");
          }
          this->ListLength(static_cast<int>(e), k, length, i);
          for (long long j = 0; j < length; ++j)
          {
            const double value = this->BinaryValue(p.ValueType, element, p.Name, i);
            if (e == static_cast<size_t>(this->FaceElement) && static_cast<int>(k) == this->FaceIndices &&
              value != std::floor(value))
            {
              this->FailHere("face " + std::to_string(i) + ": vertex index is not an integer");
            }
            this->Store(element, static_cast<int>(e), k, j, value, i);
          }
        }
        this->EndInstance(static_cast<int>(e));
      }
    }
  }

  std::string FileName;
  std::string_view Text;
  size_t Position = 0;
  long long Line = 0;
  size_t BodyStart = 0;
  Format FileFormat = Format::Ascii;
  std::vector<Element> Elements;
  int VertexElement = -1;
  int FaceElement = -1;
  int FaceIndices = -1;
  int Axis[3] = { -1, -1, -1 };
  double Point[3] = { 0, 0, 0 };
};

} // namespace

vtkStrictPLYReader::vtkStrictPLYReader()
{
  this->SetNumberOfInputPorts(0);
}

vtkStrictPLYReader::~vtkStrictPLYReader() = default;

int vtkStrictPLYReader::RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  this->LastError.clear();
  this->SetErrorCode(vtkErrorCode::NoError);
  const std::string fileName = this->FileName ? this->FileName : "";
  const auto failure = cm::io::ReadCatchingErrors(output, fileName, [&] {
    const std::string text = cm::io::ReadWholeFile(this->FileName);
    PLYParser parser(fileName, text);
    parser.Parse();

    output->Initialize();
    output->SetPoints(cm::io::PointsFromCoordinates(parser.Coordinates));
    if (parser.Offsets.size() > 1)
    {
      auto offsets = vtkSmartPointer<vtkIdTypeArray>::New();
      offsets->SetNumberOfValues(static_cast<vtkIdType>(parser.Offsets.size()));
      std::copy(parser.Offsets.begin(), parser.Offsets.end(), offsets->GetPointer(0));
      auto connectivity = vtkSmartPointer<vtkIdTypeArray>::New();
      connectivity->SetNumberOfValues(static_cast<vtkIdType>(parser.Connectivity.size()));
      std::copy(parser.Connectivity.begin(), parser.Connectivity.end(), connectivity->GetPointer(0));
      auto polys = vtkSmartPointer<vtkCellArray>::New();
      polys->SetData(offsets, connectivity);
      output->SetPolys(polys);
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

void vtkStrictPLYReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "LastError: " << (this->LastError.empty() ? "(none)" : this->LastError) << "\n";
}
