target_sources(baseplan_core PRIVATE
  arm_chain.cpp
  dls_ik.cpp
  ik_refine.cpp
  kdl_ik_solver.cpp
)
