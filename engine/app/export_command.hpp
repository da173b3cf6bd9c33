#pragma once
// `polydem export --to json|lammps|liggghts|yade CASE DIR`: see export_command.cpp.
namespace polydem {
int export_command(int argc, char** argv);
}
