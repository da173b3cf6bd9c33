#pragma once
// Every plugin, built in or loaded, by kind and name. Built-ins are registered explicitly by one
// table (plugins/builtin_plugins.cpp); libraries loaded with `plugin load PATH` add theirs.
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "params.hpp"
#include "stages.hpp"

namespace polydem {

struct PluginInfo {
  StageKind kind = StageKind::Force;
  std::string name;
  std::string summary;  // one line
  std::vector<ParamSpec> params;
  // Builds the stage from checked parameters; may throw ParamError for combinations.
  std::function<std::unique_ptr<Stage>(const ParamSet&)> create;
  std::string origin = "built-in";  // or the library's path
};

struct RegistryError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class Registry {
 public:
  // A second plugin of the same kind and name is an error, except that a loaded library may
  // override a built-in: that is allowed with a warning.
  void add(PluginInfo info);

  const PluginInfo* find(StageKind kind, const std::string& name) const;
  // Throws RegistryError listing the names that exist for the kind.
  const PluginInfo& get(StageKind kind, const std::string& name) const;
  std::vector<const PluginInfo*> of_kind(StageKind kind) const;
  std::string names_of_kind(StageKind kind) const;  // "a, b, c"

  // dlopens a plugin library and registers its plugins. Throws RegistryError when the file is
  // missing, lacks the entry point or was built for another ABI version. Returns false, and
  // does nothing, for a library already loaded (the same file, by whatever path).
  bool load_library(const std::string& path);

  // Makes every later load_library throw RegistryError(reason) without touching the file. For
  // readers of untrusted case text (the fuzzer): `plugin load PATH` would otherwise dlopen, and
  // so run the constructors of, any shared library the text happens to name.
  void refuse_loading(std::string reason) { refuse_loading_ = std::move(reason); }

  // Adds a warning for the caller to print (the case reader's notes about plugins).
  void note(std::string warning) { warnings_.push_back(std::move(warning)); }
  // Warnings raised so far (overridden built-ins, notes); the caller prints them.
  std::vector<std::string> take_warnings() { return std::move(warnings_); }

 private:
  std::vector<PluginInfo> plugins_;
  std::vector<std::string> warnings_;
  std::string loading_;  // the library being loaded, "" for built-ins
  std::string refuse_loading_;  // "" while loading is allowed
  std::vector<std::string> loaded_;  // canonical paths of the libraries loaded
};

// Hands a built stage over as the kind its registration claims, or says which plugin lied.
template <class Kind>
std::unique_ptr<Kind> stage_cast(std::unique_ptr<Stage> stage, const PluginInfo& info) {
  auto* typed = dynamic_cast<Kind*>(stage.get());
  if (!typed) throw RegistryError("plugin '" + info.name + "' did not build a " + describe(info.kind));
  stage.release();
  return std::unique_ptr<Kind>(typed);
}

}  // namespace polydem
