// deformcast: render deformation fields, compute their measures, make
// synthetic ones. The contract is SPEC "Command line".
#include "CommandLine.h"

#include <iostream>

namespace
{
const char* const Usage =
  "usage: deformcast <command> [options]\n"
  "\n"
  "commands:\n"
  "  render     render a deformation field (and its anatomy) to a PNG\n"
  "  measures   compute growth, determinant, magnitude and fold mask\n"
  "  probe      print u, J, det J, growth and the fold flag at a physical point\n"
  "  slice      draw planes through the anatomy with the field's measure, grid and arrows\n"
  "  stats      print the numbers registration evaluations report (folds, NDV, SDlogJ)\n"
  "  synth      write a synthetic deformation field with its analytic measures\n"
  "\n"
  "  deformcast render [--scalar FILE] [--field FILE | --preset NAME] [options] -o OUT.png\n"
  "  deformcast measures --field FILE [--vector-frame ras|lps] [--method central|gaussian]\n"
  "                      [--scale H] [--sigma S] [--reverse] [--timing] [--array NAME] -o OUT\n"
  "  deformcast probe --field FILE --point X,Y,Z [derivative options as for measures]\n"
  "  deformcast slice --field FILE [--scalar FILE] [--plane axial|coronal|sagittal|all]\n"
  "                   [--position MM | --index I] [--overlay NAME] [options] -o OUT.png\n"
  "  deformcast stats --field FILE [--mask FILE] [--labels FILE] [--format json|csv] [-o OUT]\n"
  "  deformcast synth --preset NAME -o OUT.vti\n"
  "\n"
  "Files: .vti, .mhd/.mha (MetaImage, incl. transformix deformationField.mhd), .nii/.nii.gz.\n"
  "Exit status: 0 on success, 2 on bad usage or bad input (one line on stderr).\n"
  "\n"
  "'deformcast <command> --help' lists the options of a command; 'deformcast --version'\n"
  "prints the version, the VTK and the OpenGL renderer.\n";
}

int main(int argc, char* argv[])
{
  if (argc < 2)
  {
    std::cerr << "deformcast: no command given (try deformcast --help)\n";
    return deformcast::ExitBadUsage;
  }
  const std::string command = argv[1];
  const std::vector<std::string> arguments(argv + 2, argv + argc);
  if (command == "--help" || command == "-h" || command == "help")
  {
    std::cout << Usage;
    return 0;
  }
  if (command == "--version")
  {
    return deformcast::RunVersion();
  }
  try
  {
    if (command == "render")
    {
      return deformcast::RunRender(arguments);
    }
    if (command == "measures")
    {
      return deformcast::RunMeasures(arguments);
    }
    if (command == "probe")
    {
      return deformcast::RunProbe(arguments);
    }
    if (command == "slice")
    {
      return deformcast::RunSlice(arguments);
    }
    if (command == "stats")
    {
      return deformcast::RunStats(arguments);
    }
    if (command == "synth")
    {
      return deformcast::RunSynth(arguments);
    }
    throw deformcast::UsageError("unknown command '" + command + "' (try deformcast --help)");
  }
  catch (const deformcast::UsageError& error)
  {
    std::cerr << "deformcast: " << error.what() << "\n";
    return deformcast::ExitBadUsage;
  }
  catch (const std::exception& error)
  {
    std::cerr << "deformcast: " << command << ": " << error.what() << "\n";
    return 1;
  }
}
