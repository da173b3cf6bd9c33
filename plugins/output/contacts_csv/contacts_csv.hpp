#pragma once
// output contacts_csv: the force network at the end of the run: contacts.csv with one row per
// touching contact, i,j (body ids; walls negative), x,y (contact point), nx,ny (unit normal
// from i to j), fn (normal force, >= 0), ft (tangential force along the normal turned +90
// degrees), fx,fy (the force i exerts on j); forces per unit depth (N/m).
#include <string>

#include "core/stages.hpp"

namespace polydem {

class ContactsCsvOutput final : public Output {
 public:
  explicit ContactsCsvOutput(std::string file) : file_(std::move(file)) {}
  void observe(const World&) override {}
  bool observes_at(long long) const override { return false; }  // writes at the end only
  void finish(const World& world) override;
  std::vector<std::string> files() const override { return {file_}; }

 private:
  std::string file_;
};

}  // namespace polydem
