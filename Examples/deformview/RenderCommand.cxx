// deformview render: an offscreen render of a scene to a PNG.
#include "CommandLine.h"

#include <vtkCamera.h>
#include <vtkColorTransferFunction.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkOpenGLGPUVolumeRayCastMapper.h>
#include <vtkPNGWriter.h>
#include <vtkPiecewiseFunction.h>
#include <vtkPointData.h>
#include <vtkFloatArray.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkVolume.h>
#include <vtkVolumeProperty.h>
#include <vtkWindowToImageFilter.h>

#include <cmath>
#include <cstdlib>
#include <iostream>

namespace deformview
{
namespace
{
const std::vector<OptionSpec> RenderOptions = {
  { "-o", "OUT.png", "where to write the image (required)" },
  { "--size", "W,H", "image size in pixels (default 300,300)" },
  { "--help", "", "show this help" },
};

// A smooth blob: the built-in scene until the deformation mapper lands.
vtkSmartPointer<vtkImageData> MakeDefaultVolume()
{
  const int n = 48;
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(n, n, n);
  vtkNew<vtkFloatArray> values;
  values->SetName("blob");
  values->SetNumberOfTuples(static_cast<vtkIdType>(n) * n * n);
  vtkIdType id = 0;
  for (int k = 0; k < n; ++k)
  {
    for (int j = 0; j < n; ++j)
    {
      for (int i = 0; i < n; ++i)
      {
        const double x = (i - n / 2.0) / n, y = (j - n / 2.0) / n, z = (k - n / 2.0) / n;
        values->SetValue(id++, static_cast<float>(std::exp(-(x * x + y * y + z * z) * 12.0)));
      }
    }
  }
  image->GetPointData()->SetScalars(values);
  return image;
}

void ParseSize(const ParsedOptions& options, int size[2])
{
  size[0] = size[1] = 300;
  if (!options.Has("--size"))
  {
    return;
  }
  const std::string text = options.Get("--size");
  const size_t comma = text.find(',');
  char* end = nullptr;
  const long width = std::strtol(text.c_str(), &end, 10);
  const bool widthOk = comma != std::string::npos && end == text.c_str() + comma;
  const long height = widthOk ? std::strtol(text.c_str() + comma + 1, &end, 10) : 0;
  if (!widthOk || *end != '\0' || width < 16 || height < 16 || width > 8192 || height > 8192)
  {
    throw UsageError("render: option --size needs W,H between 16 and 8192, not '" + text + "'");
  }
  size[0] = static_cast<int>(width);
  size[1] = static_cast<int>(height);
}
}

int RunRender(const std::vector<std::string>& arguments)
{
  const ParsedOptions options("render", RenderOptions, arguments);
  if (options.Has("--help"))
  {
    std::cout << "usage: deformview render [options] -o OUT.png\n\n" << DescribeOptions(RenderOptions);
    return 0;
  }
  if (!options.Has("-o"))
  {
    throw UsageError("render: missing -o OUT.png");
  }
  int size[2];
  ParseSize(options, size);
  if (!std::getenv("DISPLAY"))
  {
    throw UsageError("render: no X display for OpenGL (run it under xvfb-run -a)");
  }

  vtkNew<vtkOpenGLGPUVolumeRayCastMapper> mapper;
  mapper->SetInputData(MakeDefaultVolume());
  vtkNew<vtkPiecewiseFunction> opacity;
  opacity->AddPoint(0.2, 0.0);
  opacity->AddPoint(1.0, 0.3);
  vtkNew<vtkColorTransferFunction> color;
  color->AddRGBPoint(0.2, 0.2, 0.3, 0.9);
  color->AddRGBPoint(1.0, 1.0, 0.9, 0.2);
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->GetProperty()->SetScalarOpacity(opacity);
  volume->GetProperty()->SetColor(color);

  vtkNew<vtkRenderer> renderer;
  renderer->AddVolume(volume);
  renderer->SetBackground(1.0, 1.0, 1.0);
  renderer->ResetCamera();
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetSize(size[0], size[1]);
  window->AddRenderer(renderer);
  window->Render();

  vtkNew<vtkWindowToImageFilter> capture;
  capture->SetInput(window);
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(options.Get("-o").c_str());
  writer->SetInputConnection(capture->GetOutputPort());
  writer->Write();
  if (writer->GetErrorCode() != 0)
  {
    throw UsageError("render: cannot write '" + options.Get("-o") + "'");
  }
  std::cout << "wrote " << options.Get("-o") << "\n";
  return 0;
}
}
