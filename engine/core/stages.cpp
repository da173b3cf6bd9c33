// The whole-range forms of the ranged stages: one parallel pass each, for tests and tools that
// run a stage on its own. The engine's step fuses the ranges instead (engine/sim/simulation.cpp).
#include "stages.hpp"

#include "world.hpp"
#include "../sched/task_system.hpp"

namespace polydem {

void Narrowphase::detect(World& world, TaskSystem& tasks) {
  tasks.parallel_for(world.contacts.size(), kContactGrain,
                     [&](std::size_t begin, std::size_t end, unsigned) { detect_range(world, begin, end); });
}

void ForceLaw::compute(World& world, TaskSystem& tasks) {
  tasks.parallel_for(world.contacts.size(), kContactGrain,
                     [&](std::size_t begin, std::size_t end, unsigned) { compute_range(world, begin, end); });
}

void Integrator::predict(World& world, TaskSystem& tasks) {
  tasks.parallel_for(world.bodies.size(), kBodyGrain,
                     [&](std::size_t begin, std::size_t end, unsigned) { predict_range(world, begin, end); });
}

void Integrator::correct(World& world, TaskSystem& tasks) {
  tasks.parallel_for(world.bodies.size(), kBodyGrain,
                     [&](std::size_t begin, std::size_t end, unsigned) { correct_range(world, begin, end); });
}

}  // namespace polydem
