# Physics: the ragdoll world over the compiled rig, and the scene driver. Depends on the core only.
add_library(sinew_physics scene.cpp)
add_library(sinew::physics ALIAS sinew_physics)
set_target_properties(sinew_physics PROPERTIES EXPORT_NAME physics)
target_link_libraries(sinew_physics PUBLIC sinew_core)
# The private headers (articulation.hpp, world_impl.hpp) stay here.
target_include_directories(sinew_physics PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# The world's stages.
target_sources(sinew_physics PRIVATE world.cpp character.cpp broad_phase.cpp narrow_phase.cpp islands.cpp xpbd_solver.cpp
                                     xpbd_contacts.cpp xpbd_ccd.cpp swept.cpp runaway.cpp articulated.cpp
                                     articulated_contacts.cpp ball_joint.cpp)
# The articulated solver.
target_sources(sinew_physics PRIVATE articulation.cpp articulation_ball.cpp articulation_factor.cpp articulation_momentum.cpp
                                     articulation_step.cpp)
# The solvers' small quaternion and vector helpers inline at -O3; sqrt without errno. No
# -ffast-math: the runaway check relies on isfinite.
target_compile_options(sinew_physics PRIVATE $<$<NOT:$<CONFIG:Debug>>:-O3> -fno-math-errno -fno-trapping-math)
