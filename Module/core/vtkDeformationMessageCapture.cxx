#include "vtkDeformationMessageCapture.h"

#include "vtkObjectFactory.h"
#include "vtkOutputWindow.h"

#include <cctype>

namespace
{
/// VTK's "ERROR: In file, line N\nvtkClass (0x...): text\n\n" to "text" on one line.
std::string OneLine(const std::string& report)
{
  std::string text = report;
  const size_t firstLineEnd = text.find('\n');
  const std::string firstLine = text.substr(0, firstLineEnd);
  if (firstLine.find(": In ") != std::string::npos &&
    firstLine.find(", line ") != std::string::npos)
  {
    text = firstLineEnd == std::string::npos ? "" : text.substr(firstLineEnd + 1);
  }
  const size_t objectEnd = text.find("): ");
  if (text.compare(0, 3, "vtk") == 0 && objectEnd != std::string::npos &&
    text.find(" (") < objectEnd)
  {
    text = text.substr(objectEnd + 3);
  }
  std::string line;
  for (char character : text)
  {
    const bool space = std::isspace(static_cast<unsigned char>(character)) != 0;
    if (!space)
    {
      line += character;
    }
    else if (!line.empty() && line.back() != ' ')
    {
      line += ' ';
    }
  }
  while (!line.empty() && line.back() == ' ')
  {
    line.pop_back();
  }
  return line;
}

class MessageCollector : public vtkOutputWindow
{
public:
  static MessageCollector* New();
  vtkTypeMacro(MessageCollector, vtkOutputWindow);

  void DisplayErrorText(const char* text) override
  {
    this->ErrorSeen = true;
    Keep(this->FirstError, text);
  }
  void DisplayWarningText(const char* text) override { Keep(this->FirstWarning, text); }
  void DisplayGenericWarningText(const char* text) override { Keep(this->FirstWarning, text); }
  void DisplayText(const char*) override {}
  void DisplayDebugText(const char*) override {}

  bool ErrorSeen = false;
  std::string FirstError;
  std::string FirstWarning;

private:
  static void Keep(std::string& first, const char* text)
  {
    if (first.empty() && text)
    {
      first = OneLine(text);
    }
  }
};
vtkStandardNewMacro(MessageCollector);
}

vtkDeformationMessageCapture::vtkDeformationMessageCapture()
  : Previous(vtkOutputWindow::GetInstance())
  , Collector(vtkSmartPointer<MessageCollector>::New())
  , PreviousLoggerVerbosity(vtkLogger::GetCurrentVerbosityCutoff())
{
  vtkOutputWindow::SetInstance(this->Collector);
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
}

vtkDeformationMessageCapture::~vtkDeformationMessageCapture()
{
  vtkLogger::SetStderrVerbosity(this->PreviousLoggerVerbosity);
  vtkOutputWindow::SetInstance(this->Previous);
}

bool vtkDeformationMessageCapture::HasError() const
{
  return static_cast<MessageCollector*>(this->Collector.Get())->ErrorSeen;
}

std::string vtkDeformationMessageCapture::GetFirstMessage() const
{
  const auto* collector = static_cast<MessageCollector*>(this->Collector.Get());
  return collector->FirstError.empty() ? collector->FirstWarning : collector->FirstError;
}
