#include "registry.hpp"

#include <dlfcn.h>
#include <stdlib.h>
#include <sys/stat.h>

#include <algorithm>

#include "plugin_api.hpp"

namespace polydem {

const char* to_string(StageKind kind) {
  switch (kind) {
    case StageKind::Broadphase: return "broadphase";
    case StageKind::Narrowphase: return "narrowphase";
    case StageKind::Force: return "force";
    case StageKind::Integrator: return "integrator";
    case StageKind::Source: return "source";
    case StageKind::Boundary: return "boundary";
    case StageKind::Probe: return "probe";
    case StageKind::Output: return "output";
  }
  return "?";
}

const char* describe(StageKind kind) {
  switch (kind) {
    case StageKind::Broadphase: return "broadphase";
    case StageKind::Narrowphase: return "narrowphase";
    case StageKind::Force: return "force law";
    case StageKind::Integrator: return "integrator";
    case StageKind::Source: return "source";
    case StageKind::Boundary: return "boundary";
    case StageKind::Probe: return "probe";
    case StageKind::Output: return "output";
  }
  return "?";
}

void Registry::add(PluginInfo info) {
  if (info.name.empty() || !info.create)
    throw RegistryError("a " + std::string(describe(info.kind)) + " plugin needs a name and a factory");
  if (!loading_.empty()) info.origin = loading_;
  for (auto& existing : plugins_) {
    if (existing.kind != info.kind || existing.name != info.name) continue;
    if (existing.origin == "built-in" && info.origin != "built-in") {
      warnings_.push_back(std::string(describe(info.kind)) + " '" + info.name +
                          "' from " + info.origin + " overrides the built-in one");
      existing = std::move(info);
      return;
    }
    throw RegistryError("two " + std::string(describe(info.kind)) + " plugins are named '" + info.name +
                        "' (" + existing.origin + " and " + info.origin + ")");
  }
  plugins_.push_back(std::move(info));
}

const PluginInfo* Registry::find(StageKind kind, const std::string& name) const {
  for (const auto& p : plugins_)
    if (p.kind == kind && p.name == name) return &p;
  return nullptr;
}

std::string Registry::names_of_kind(StageKind kind) const {
  std::string list;
  for (const PluginInfo* p : of_kind(kind)) list += (list.empty() ? "" : ", ") + p->name;
  return list.empty() ? "(none)" : list;
}

const PluginInfo& Registry::get(StageKind kind, const std::string& name) const {
  if (const PluginInfo* p = find(kind, name)) return *p;
  throw RegistryError("unknown " + std::string(describe(kind)) + " '" + name + "'; available: " +
                      names_of_kind(kind));
}

std::vector<const PluginInfo*> Registry::of_kind(StageKind kind) const {
  std::vector<const PluginInfo*> out;
  for (const auto& p : plugins_)
    if (p.kind == kind) out.push_back(&p);
  return out;
}

bool Registry::load_library(const std::string& path) {
  if (!refuse_loading_.empty()) throw RegistryError(refuse_loading_);
  struct stat st;
  if (stat(path.c_str(), &st) != 0) throw RegistryError("plugin library '" + path + "' does not exist");
  char* resolved = realpath(path.c_str(), nullptr);
  const std::string canonical = resolved ? resolved : path;
  std::free(resolved);
  if (std::find(loaded_.begin(), loaded_.end(), canonical) != loaded_.end()) return false;
  // Libraries stay loaded for the life of the process: their factories and vtables are used
  // until exit.
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) throw RegistryError("cannot load plugin library '" + path + "': " + dlerror());
  auto entry = reinterpret_cast<PluginEntryPoint>(dlsym(handle, kPluginEntryPointName));
  if (!entry)
    throw RegistryError("'" + path + "' is not a polydem plugin library: it does not export " +
                        kPluginEntryPointName + "()");
  const PluginLibrary* lib = entry();
  if (!lib) throw RegistryError("'" + path + "': " + kPluginEntryPointName + "() returned nothing");
  if (lib->abi_version != kPluginAbiVersion)
    throw RegistryError("plugin library '" + path + "' was built for plugin ABI version " +
                        std::to_string(lib->abi_version) + ", this polydem has version " +
                        std::to_string(kPluginAbiVersion) + "; rebuild the library against this polydem");
  loading_ = path;
  try {
    lib->register_plugins(*this);
  } catch (...) {
    loading_.clear();
    throw;
  }
  loading_.clear();
  loaded_.push_back(canonical);
  return true;
}

}  // namespace polydem
