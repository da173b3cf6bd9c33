// A build made with POLYDEM_SIMD=avx2 stops with a message on a CPU without AVX2, before any of
// its code runs, instead of dying of an illegal instruction somewhere: a binary copied to an
// older machine than the one it was built for says what to do. This file is compiled for plain
// x86-64 (engine/CMakeLists.txt), and its check runs among the engine library's first
// constructors, before those of the code that uses the wider instructions.
#include <cstring>
#include <unistd.h>

namespace polydem {
namespace {

[[gnu::constructor(101)]] void require_the_built_for_instructions() {
  if (std::strcmp(POLYDEM_SIMD_NAME, "avx2") != 0) return;
#if defined(__x86_64__) || defined(__i386__)
  __builtin_cpu_init();  // needed when called before the constructors
  if (__builtin_cpu_supports("avx2")) return;
  static const char kMessage[] =
      "polydem: this build uses AVX2 instructions (cmake -DPOLYDEM_SIMD=avx2), which this CPU does not have;\n"
      "         rebuild with -DPOLYDEM_SIMD=sse2 (the default; the results are the same)\n";
  // write(2), not stdio: nothing of the C++ runtime is needed, or may be initialised yet.
  [[maybe_unused]] const ssize_t written = write(STDERR_FILENO, kMessage, sizeof kMessage - 1);
  _exit(70);  // EX_SOFTWARE
#endif
}

}  // namespace
}  // namespace polydem
