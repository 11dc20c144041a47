# fusion/: frame assembly, 4D association, tracking, two-stage fitting (Ceres), feedback
# rendering, output writers and the quality report (target tcap_fusion). Plain algorithms:
# no DDS here; the fusion node is fusion/node (tcap_fusion_node).
add_library(tcap_fusion
  assembly/frame_assembler.cc
  assembly/frame_id_guard.cc
  association/association_options.cc
  association/bone_check.cc
  association/candidate_graph.cc
  association/four_d_associator.cc
  association/ghost_check.cc
  association/shared_limbs.cc
  association/joint_completion.cc
  association/limb_swap.cc
  association/motion_check.cc
  association/person_proposals.cc
  association/skeleton_triangulation.cc
  association/track_assignment.cc
  feedback/extremity_refinement.cc
  feedback/render_occupancy.cc
  fitting/body_initializer.cc
  fitting/fitting_costs.cc
  fitting/fitting_options.cc
  fitting/joint_limits.cc
  fitting/model_state.cc
  fitting/person_fitter.cc
  fitting/total_fitter.cc
  output/overlay_drawing.cc
  output/overlay_mesh.cc
  output/overlay_mosaic.cc
  output/overlay_style.cc
  output/smpl_writer.cc
  pipeline/fusion_pipeline.cc
  quality/bone_statistics.cc
  quality/motion_statistics.cc
  quality/part_rates.cc
  quality/plot_drawing.cc
  quality/quality_json.cc
  quality/quality_plots.cc
  quality/quality_report.cc
  quality/quality_table.cc
  quality/reprojection_error.cc
  quality/sample_statistics.cc
  quality/track_samples.cc
  tracking/bone_lengths.cc
  tracking/one_euro_filter.cc
  tracking/person_track.cc)
target_include_directories(tcap_fusion PUBLIC ${CMAKE_SOURCE_DIR})
# OpenCV core and imgproc are public: the overlay drawing (fusion/output/overlay_*.h) draws on
# cv::Mat and the quality report's plots are cv::Mat (fusion/quality/quality_plots.h);
# imgcodecs writes them as PNG. Never videoio here (see orchestration/nodes/edge_command.cc):
# video I/O stays in orchestration.
target_link_libraries(tcap_fusion PUBLIC tcap_common Ceres::ceres opencv_core opencv_imgproc
  PRIVATE nlohmann_json::nlohmann_json fmt::fmt opencv_imgcodecs)

add_subdirectory(export)
add_subdirectory(viewer)
add_subdirectory(node)
