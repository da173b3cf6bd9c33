// The fuzz target for the case reader: any bytes go in as a case file's text, read with every
// built-in plugin registered, as `polydem run` would read them. A CaseError is the reader doing
// its job (the documented outcome for bad input, see case/case_reader.hpp); anything else
// escaping, and any crash, sanitizer report or hang, is a finding. libFuzzer turns an uncaught
// exception into a crash report, so nothing but CaseError is caught here.
//
// The same function is linked twice: into the libFuzzer program (POLYDEM_FUZZ=ON, clang) and
// into case_reader_replay, which the normal test suite uses to read the committed corpus.
#include <cstddef>
#include <cstdint>
#include <string>

#include "builtin_plugins.hpp"
#include "case/case_reader.hpp"

namespace {

// One registry for the whole process: reading never changes it (loading, the only thing that
// could, is refused), and registering 23 plugins per input would halve the executions per second.
polydem::Registry& fuzz_registry() {
  static polydem::Registry* registry = [] {
    auto* r = new polydem::Registry;  // never freed: libFuzzer exits without running destructors
    polydem::register_builtin_plugins(*r);
    // `plugin load PATH` must not dlopen whatever file a mutated input names; refused loading is
    // a RegistryError, which the reader reports as a CaseError like a missing library.
    r->refuse_loading("plugin loading is disabled while fuzzing");
    return r;
  }();
  return *registry;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    polydem::read_case_text(text, "fuzz.case", {}, fuzz_registry());
  } catch (const polydem::CaseError&) {
    // Bad input, reported as documented.
  }
  return 0;
}
