// Collects the error messages a VTK object reports (vtkErrorMacro fires an
// ErrorEvent with the message as call data, vtkWarningMacro a WarningEvent),
// so tests can assert on them.
#pragma once

#include "vtkCommand.h"
#include "vtkObject.h"

#include <string>

class ErrorCatcher : public vtkCommand
{
public:
  static ErrorCatcher* New() { return new ErrorCatcher; }
  void Execute(vtkObject*, unsigned long, void* callData) override
  {
    this->Messages += static_cast<const char*>(callData);
    this->Messages += "\n";
  }
  void watch(vtkObject* object) { object->AddObserver(vtkCommand::ErrorEvent, this); }
  void watchWarnings(vtkObject* object) { object->AddObserver(vtkCommand::WarningEvent, this); }
  bool saw(const std::string& words) const { return this->Messages.find(words) != std::string::npos; }
  void clear() { this->Messages.clear(); }
  std::string Messages;
};
