#pragma once
// Reads LAMMPS-style case files: one command per line, words separated by blanks, '#' starts a
// comment, ${name} is replaced by a variable's value. Variables come from `variable NAME VALUE`
// lines and from the command line (-var NAME VALUE); the command line wins, so a case file's
// `variable` lines are its defaults and an ensemble is one shell loop over -var seed N.
//
// Commands:
//   variable NAME VALUE          timestep DT            gravity GX GY
//   plugin load PATH             run N [until settled [tolerance R] [hold T]]
//   checkpoint every N           (a setting of the whole run; see CaseScript)
//   include PATH                 reads PATH's lines here (a relative PATH from this file's folder
//                                when not found from the current one); errors name PATH's line
//   print TEXT...                prints TEXT (variables substituted) when the run comes to it
//   read_checkpoint PATH         the world of a checkpoint (bodies, contacts and their history,
//                                the clock, gravity, time step) replaces this case's, as LAMMPS's
//                                read_restart: a finished run goes on with new commands
//   broadphase|narrowphase|force|integrator NAME [key value]...   (one of each; a new line replaces)
//   source|boundary|probe|output NAME [key value]...              (any number)
//
// A line may hold at most 1 MiB once its variables are substituted (more is a CaseError), so
// variables that repeat each other cannot make a small file ask for gigabytes.
#include <map>
#include <string>

#include "case_script.hpp"

namespace polydem {

using Variables = std::map<std::string, std::string>;

// Throws CaseError for any problem; loads plugin libraries into `registry` as it reads.
CaseScript read_case_file(const std::string& path, const Variables& command_line, Registry& registry);

// The same for text in memory (tests, generated cases). `name` stands for the file in messages;
// relative plugin paths resolve against `base_dir` when not found from the current directory.
CaseScript read_case_text(const std::string& text, const std::string& name, const Variables& command_line,
                          Registry& registry, const std::string& base_dir = ".");

}  // namespace polydem
