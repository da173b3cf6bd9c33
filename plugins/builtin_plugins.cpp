// The one table of built-in plugins: one line per plugin, called explicitly. No static
// constructors, which a static link can silently drop.
#include "builtin_plugins.hpp"

namespace polydem {

void register_brute_force(Registry&);
void register_sweep_and_prune(Registry&);
void register_cell_list(Registry&);
void register_exhaustive(Registry&);
void register_closest_feature(Registry&);
void register_hooke(Registry&);
void register_overlap_area(Registry&);
void register_overlap_area_cgal(Registry&);
void register_velocity_verlet(Registry&);
void register_gear(Registry&);
void register_fill_region(Registry&);
void register_point_source(Registry&);
void register_rain(Registry&);
void register_particle(Registry&);
void register_file_source(Registry&);
void register_box(Registry&);
void register_drain(Registry&);
void register_wall_force(Registry&);
void register_base_pressure(Registry&);
void register_stress_field(Registry&);
void register_thermo(Registry&);
void register_particles_csv(Registry&);
void register_contacts_csv(Registry&);
void register_vtk(Registry&);

void register_builtin_plugins(Registry& registry) {
  register_brute_force(registry);      // broadphase
  register_sweep_and_prune(registry);  // broadphase
  register_cell_list(registry);        // broadphase
  register_exhaustive(registry);       // narrowphase
  register_closest_feature(registry);  // narrowphase
  register_hooke(registry);            // force
  register_overlap_area(registry);     // force
  register_overlap_area_cgal(registry);  // force
  register_velocity_verlet(registry);  // integrator
  register_gear(registry);             // integrator
  register_fill_region(registry);      // source
  register_point_source(registry);     // source
  register_rain(registry);             // source
  register_particle(registry);         // source
  register_file_source(registry);      // source
  register_box(registry);              // boundary
  register_drain(registry);            // boundary
  register_wall_force(registry);       // probe
  register_base_pressure(registry);    // probe
  register_stress_field(registry);     // probe
  register_thermo(registry);           // output
  register_particles_csv(registry);    // output
  register_contacts_csv(registry);     // output
  register_vtk(registry);              // output
}

}  // namespace polydem
