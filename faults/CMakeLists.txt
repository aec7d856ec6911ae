# SPDX-License-Identifier: MIT
# The fault-injection layer: physical fault descriptions → sim::MeshPerturbation data.
gearsim_module(faults
  flank_faults.cpp
  iso1328.cpp
  perturbation.cpp
)
target_link_libraries(gearsim_faults PUBLIC gearsim::sim)
