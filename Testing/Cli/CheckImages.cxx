// Checks on the PNGs that deformcast render writes, for the Cli tests:
//   CheckImages differ A B MIN        at least MIN of the pixels differ
//   CheckImages same A B              every pixel is the same
//   CheckImages offset IMAGE COL ROW  the drawn pixels' centroid lies right
//                                     (+1) or left (-1) of the centre, below
//                                     (+1) or above (-1) it; 0 skips an axis
//   CheckImages count IMAGE CLASS MIN MAX [X0,Y0,X1,Y1]  pixels of CLASS
//                                     (growth, shrinkage, drawn, outline) are
//                                     in [MIN, MAX] of the image, or of its
//                                     columns X0..X1 and rows Y0..Y1 (from the
//                                     top, inclusive) where given
//   CheckImages overlap TRUTH IMAGE CLASS MIN  of TRUTH's CLASS pixels at
//                                     least MIN are CLASS in IMAGE too
// Fractions are of the image's pixels. Exit 0 when the check holds, 1 with a
// line saying why otherwise, 2 for bad usage or an unreadable image.
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>
#include <vtkSmartPointer.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <string>

namespace
{
struct Image
{
  int Width = 0;
  int Height = 0;
  int Components = 0;
  vtkSmartPointer<vtkImageData> Data;

  // Row 0 at the top, as the image is seen.
  const unsigned char* Pixel(int column, int row) const
  {
    return static_cast<const unsigned char*>(
      this->Data->GetScalarPointer(column, this->Height - 1 - row, 0));
  }
};

bool Read(const std::string& path, Image& image)
{
  vtkNew<vtkPNGReader> reader;
  if (!reader->CanReadFile(path.c_str()))
  {
    std::cerr << "CheckImages: '" << path << "' is not a readable PNG\n";
    return false;
  }
  reader->SetFileName(path.c_str());
  reader->Update();
  image.Data = reader->GetOutput();
  int dimensions[3];
  image.Data->GetDimensions(dimensions);
  image.Width = dimensions[0];
  image.Height = dimensions[1];
  image.Components = image.Data->GetNumberOfScalarComponents();
  return image.Components >= 3;
}

int Difference(const unsigned char* a, const unsigned char* b)
{
  return std::max(std::abs(a[0] - b[0]), std::max(std::abs(a[1] - b[1]), std::abs(a[2] - b[2])));
}

// The classes by hue, composited over any light or dark background: growth
// is blue (default 0.2, 0.4, 1), shrinkage yellow (1, 0.85, 0.1); outline
// is Explore's green slice outline (0, 0.6, 0.2).
using Classifier = std::function<bool(const unsigned char*)>;

bool ClassOf(const std::string& name, const Image& image, Classifier& classifier)
{
  if (name == "growth")
  {
    classifier = [](const unsigned char* p) { return p[2] > p[0] + 40 && p[2] > p[1] + 20; };
  }
  else if (name == "shrinkage")
  {
    classifier = [](const unsigned char* p) { return p[0] > p[2] + 40 && p[1] > p[2] + 30; };
  }
  else if (name == "outline")
  {
    classifier = [](const unsigned char* p) { return p[1] > p[0] + 60 && p[1] > p[2] + 40; };
  }
  else if (name == "drawn")
  {
    // Anything unlike the background, which the top-left corner shows.
    const unsigned char* corner = image.Pixel(0, 0);
    const unsigned char background[3] = { corner[0], corner[1], corner[2] };
    classifier = [background](const unsigned char* p) { return Difference(p, background) > 24; };
  }
  else
  {
    std::cerr << "CheckImages: unknown class '" << name
              << "' (growth, shrinkage, drawn, outline)\n";
    return false;
  }
  return true;
}

int Sign(double value, double deadZone)
{
  return value > deadZone ? 1 : (value < -deadZone ? -1 : 0);
}
}

int main(int argc, char* argv[])
{
  const std::string check = argc > 1 ? argv[1] : "";
  Image a, b;
  Classifier classify;
  if ((check == "differ" && argc == 5) || (check == "same" && argc == 4))
  {
    if (!Read(argv[2], a) || !Read(argv[3], b))
    {
      return 2;
    }
    if (a.Width != b.Width || a.Height != b.Height)
    {
      std::cout << "the images' sizes differ\n";
      return check == "differ" ? 0 : 1;
    }
    long differing = 0;
    for (int row = 0; row < a.Height; ++row)
    {
      for (int column = 0; column < a.Width; ++column)
      {
        differing += Difference(a.Pixel(column, row), b.Pixel(column, row)) > 8;
      }
    }
    const double fraction = static_cast<double>(differing) / (a.Width * a.Height);
    std::cout << "differing fraction " << fraction << "\n";
    if (check == "same")
    {
      return differing == 0 ? 0 : 1;
    }
    return fraction >= std::atof(argv[4]) ? 0 : 1;
  }
  if (check == "offset" && argc == 5)
  {
    if (!Read(argv[2], a) || !ClassOf("drawn", a, classify))
    {
      return 2;
    }
    double sum[2] = { 0.0, 0.0 };
    long count = 0;
    for (int row = 0; row < a.Height; ++row)
    {
      for (int column = 0; column < a.Width; ++column)
      {
        if (classify(a.Pixel(column, row)))
        {
          sum[0] += column;
          sum[1] += row;
          ++count;
        }
      }
    }
    if (count == 0)
    {
      std::cout << "nothing is drawn\n";
      return 1;
    }
    const double offset[2] = { (sum[0] / count + 0.5) / a.Width - 0.5,
      (sum[1] / count + 0.5) / a.Height - 0.5 };
    std::cout << "centroid offset " << offset[0] << " " << offset[1] << " (of the size)\n";
    const int expected[2] = { std::atoi(argv[3]), std::atoi(argv[4]) };
    for (int axis = 0; axis < 2; ++axis)
    {
      if (expected[axis] != 0 && Sign(offset[axis], 0.05) != expected[axis])
      {
        std::cout << (axis == 0 ? "column" : "row") << " offset has the wrong side\n";
        return 1;
      }
    }
    return 0;
  }
  if (check == "count" && (argc == 6 || argc == 7))
  {
    if (!Read(argv[2], a) || !ClassOf(argv[3], a, classify))
    {
      return 2;
    }
    int region[4] = { 0, 0, a.Width - 1, a.Height - 1 };
    if (argc == 7)
    {
      char commas[3] = { 0, 0, 0 };
      if (std::sscanf(argv[6], "%d%c%d%c%d%c%d", &region[0], &commas[0], &region[1], &commas[1],
            &region[2], &commas[2], &region[3]) != 7 ||
        commas[0] != ',' || commas[1] != ',' || commas[2] != ',' || region[0] < 0 ||
        region[1] < 0 || region[2] >= a.Width || region[3] >= a.Height || region[0] > region[2] ||
        region[1] > region[3])
      {
        std::cerr << "CheckImages: '" << argv[6] << "' is not a region X0,Y0,X1,Y1 of the image\n";
        return 2;
      }
    }
    long count = 0;
    for (int row = region[1]; row <= region[3]; ++row)
    {
      for (int column = region[0]; column <= region[2]; ++column)
      {
        count += classify(a.Pixel(column, row));
      }
    }
    const double fraction =
      static_cast<double>(count) / ((region[2] - region[0] + 1.0) * (region[3] - region[1] + 1.0));
    std::cout << argv[3] << " fraction " << fraction << "\n";
    return fraction >= std::atof(argv[4]) && fraction <= std::atof(argv[5]) ? 0 : 1;
  }
  if (check == "overlap" && argc == 6)
  {
    if (!Read(argv[2], a) || !Read(argv[3], b) || !ClassOf(argv[4], a, classify))
    {
      return 2;
    }
    if (a.Width != b.Width || a.Height != b.Height)
    {
      std::cout << "the images' sizes differ\n";
      return 1;
    }
    long truth = 0, both = 0;
    for (int row = 0; row < a.Height; ++row)
    {
      for (int column = 0; column < a.Width; ++column)
      {
        if (classify(a.Pixel(column, row)))
        {
          ++truth;
          both += classify(b.Pixel(column, row));
        }
      }
    }
    const double fraction = truth ? static_cast<double>(both) / truth : 0.0;
    std::cout << argv[4] << ": " << truth << " pixels in the truth, overlap " << fraction << "\n";
    return truth > 0 && fraction >= std::atof(argv[5]) ? 0 : 1;
  }
  std::cerr << "usage: CheckImages differ A B MIN | same A B | offset IMAGE COL ROW | count "
               "IMAGE CLASS MIN MAX [X0,Y0,X1,Y1] | overlap TRUTH IMAGE CLASS MIN\n";
  return 2;
}
