// deformview: render deformation fields, compute their measures, make
// synthetic ones. The contract is SPEC "Command line".
#include "CommandLine.h"

#include <iostream>

namespace
{
const char* const Usage =
  "usage: deformview <command> [options]\n"
  "\n"
  "commands:\n"
  "  render     render a deformation field (and its anatomy) to a PNG\n"
  "  measures   compute growth, determinant, magnitude and fold mask\n"
  "  synth      write a synthetic deformation field with its analytic measures\n"
  "\n"
  "  deformview render [--scalar FILE] [--field FILE | --preset NAME] [options] -o OUT.png\n"
  "  deformview measures --field FILE [--method central|gaussian] [--scale H] [--sigma S]\n"
  "                      [--reverse] [--timing] [--array NAME] -o OUT\n"
  "  deformview synth --preset NAME -o OUT.vti\n"
  "\n"
  "Files: .vti, .mhd/.mha (MetaImage, incl. transformix deformationField.mhd), .nii/.nii.gz.\n"
  "Exit status: 0 on success, 2 on bad usage or bad input (one line on stderr).\n"
  "\n"
  "'deformview <command> --help' lists the options of a command.\n";
}

int main(int argc, char* argv[])
{
  if (argc < 2)
  {
    std::cerr << "deformview: no command given (try deformview --help)\n";
    return deformview::ExitBadUsage;
  }
  const std::string command = argv[1];
  const std::vector<std::string> arguments(argv + 2, argv + argc);
  if (command == "--help" || command == "-h" || command == "help")
  {
    std::cout << Usage;
    return 0;
  }
  try
  {
    if (command == "render")
    {
      return deformview::RunRender(arguments);
    }
    if (command == "measures")
    {
      return deformview::RunMeasures(arguments);
    }
    if (command == "synth")
    {
      return deformview::RunSynth(arguments);
    }
    throw deformview::UsageError("unknown command '" + command + "' (try deformview --help)");
  }
  catch (const deformview::UsageError& error)
  {
    std::cerr << "deformview: " << error.what() << "\n";
    return deformview::ExitBadUsage;
  }
  catch (const std::exception& error)
  {
    std::cerr << "deformview: " << command << ": " << error.what() << "\n";
    return 1;
  }
}
