// Helpers of the IO tests: a per-test temporary folder, and running a reader while recording (not printing)
// the error events it raises.
#pragma once

#include <vtkCommand.h>
#include <vtkDataObject.h>
#include <vtkExecutive.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>
#include <vector>

namespace cmtest
{

/// A fresh folder for one test, removed afterwards.
class TempDir
{
public:
  TempDir()
  {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = std::string("cmIOTests-") + (info ? info->test_suite_name() : "x") + "-" +
      (info ? info->name() : "x") + "-" + std::to_string(::getpid());
    for (char& c : name)
    {
      if (c == '/')
      {
        c = '_';
      }
    }
    this->Path = std::filesystem::temp_directory_path() / name;
    std::filesystem::remove_all(this->Path);
    std::filesystem::create_directories(this->Path);
  }
  ~TempDir()
  {
    std::error_code ec;
    std::filesystem::remove_all(this->Path, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  std::string File(const std::string& name) const { return (this->Path / name).string(); }

  /// Writes `content` byte for byte and returns the file's path.
  std::string Write(const std::string& name, const std::string& content) const
  {
    const std::string path = this->File(name);
    std::ofstream out(path, std::ios::binary);
    out << content;
    return path;
  }

  std::filesystem::path Path;
};

/// Records the messages of ErrorEvent/WarningEvent; observing an object also keeps VTK from printing them.
class EventRecorder : public vtkCommand
{
public:
  static EventRecorder* New() { return new EventRecorder; }
  void Execute(vtkObject*, unsigned long eventId, void* callData) override
  {
    const std::string message = callData ? static_cast<const char*>(callData) : "";
    (eventId == vtkCommand::ErrorEvent ? this->Errors : this->Warnings).push_back(message);
  }
  void Watch(vtkObject* object)
  {
    object->AddObserver(vtkCommand::ErrorEvent, this);
    object->AddObserver(vtkCommand::WarningEvent, this);
  }
  std::vector<std::string> Errors, Warnings;
};

/// Result of running a reader once.
struct ReadOutcome
{
  vtkSmartPointer<vtkDataObject> Output; // the reader's output object (may be empty)
  unsigned long ErrorCode = 0;
  std::string LastError;
  std::vector<std::string> ErrorEvents; // errors the reader itself raised

  vtkPolyData* Poly() const { return vtkPolyData::SafeDownCast(this->Output); }
};

/// Runs a reader class with GetLastError() (vtkOFFReader, vtkGuMeshReader, vtkMeshReader) on `path`.
template <class Reader>
ReadOutcome RunReader(Reader* reader, const std::string& path)
{
  vtkSmartPointer<EventRecorder> readerEvents = vtkSmartPointer<EventRecorder>::New();
  vtkSmartPointer<EventRecorder> executiveEvents = vtkSmartPointer<EventRecorder>::New();
  readerEvents->Watch(reader);
  executiveEvents->Watch(reader->GetExecutive());
  reader->SetFileName(path.empty() ? nullptr : path.c_str());
  ReadOutcome outcome;
  reader->Update();
  outcome.Output = reader->GetOutputDataObject(0);
  outcome.ErrorCode = reader->GetErrorCode();
  outcome.LastError = reader->GetLastError();
  outcome.ErrorEvents = readerEvents->Errors;
  reader->RemoveObserver(readerEvents);
  reader->GetExecutive()->RemoveObserver(executiveEvents);
  return outcome;
}

template <class Reader>
ReadOutcome RunReader(const std::string& path)
{
  vtkSmartPointer<Reader> reader = vtkSmartPointer<Reader>::New();
  return RunReader(reader.Get(), path);
}

} // namespace cmtest
