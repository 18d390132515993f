#pragma once
// The fracas command line: fracas FILE.prm [--set "Section/Name=value" ...] [--output-dir DIR]
//                          fracas --print-parameters | --help
// Exit status: 0 success, 2 input error, 3 numerical failure.
namespace dealii
{
  class ParameterHandler;
}

namespace fracas
{
  int run_main(int argc, char **argv);
  /** Declares every parameter of every registered plugin (what --print-parameters shows). */
  void declare_parameters(dealii::ParameterHandler &prm);
}
