#pragma once
// `polydem bench`: the throughput of the full pipeline on a dense packing, with no pouring so
// that it starts in seconds. Prints JSON.
namespace polydem {
int bench_command(int argc, char** argv);
}  // namespace polydem
