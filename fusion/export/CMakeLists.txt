# fusion/export: a run's outputs as files other tools read (target tcap_export): BVH
# animations, glTF (tinygltf) and FBX (Assimp) skinned meshes with their animation for
# animation tools and engines, TRC markers for OpenSim. Every animation
# format writes one shared animated skeleton (animated_skeleton.h), posed with the body
# model's forward kinematics from the run's fits (person_animation.h); marker formats
# write the 3D keypoints (marker_track.h); vmc_* streams the fitted people live to engines
# (VMC over OSC).
add_library(tcap_export
  animated_skeleton.cc
  bvh_writer.cc
  fbx_fixup.cc
  fbx_writer.cc
  gltf_writer.cc
  humanoid_joints.cc
  marker_track.cc
  person_animation.cc
  run_export.cc
  run_outputs.cc
  skinned_mesh.cc
  text_file.cc
  trc_writer.cc
  vmc_frame.cc
  vmc_sender.cc)
target_include_directories(tcap_export PUBLIC ${CMAKE_SOURCE_DIR})
# liblo (Debian's liblo-dev): OSC over UDP for the live VMC stream.
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBLO REQUIRED IMPORTED_TARGET GLOBAL liblo)
target_link_libraries(tcap_export PUBLIC tcap_fusion tcap_common PRIVATE fmt::fmt TinyGLTF::TinyGLTF assimp::assimp
  PkgConfig::LIBLO)
