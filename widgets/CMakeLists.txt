# hexplots (widgets/plots/): Qwt plot classes shared by the headless figures and the
# workbench's docks. Qt5 Widgets + Qwt; no OSG, no ODE.
add_library(hexplots STATIC
  plots/plot_style.cpp
  plots/time_series_plot.cpp
  plots/decimating_curve.cpp
  plots/stepping_diagram_plot.cpp
  plots/figure_export.cpp
  plots/plot_data.cpp
  plots/landscape_plot.cpp
  plots/motor_map_plot.cpp
  plots/box_plot.cpp
)
target_include_directories(hexplots PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hexplots PUBLIC Qt5::Widgets Qt5::Svg Qt5::PrintSupport PkgConfig::QWT PRIVATE hexafly_options)
target_compile_definitions(hexplots PUBLIC QT_NO_KEYWORDS)

# hexfigures (widgets/figures/): the headless figures of runs, studies and the paper report, drawn
# with the plot classes; used by the command line and the workbench.
add_library(hexfigures STATIC
  figures/learn_figures.cpp
  figures/study_figures.cpp
  figures/paper_fig_5_2.cpp
  figures/report_painter.cpp
)
target_link_libraries(hexfigures PUBLIC hexplots hexlab PRIVATE hexafly_options)

# hexviz + workbench (widgets/scene, widgets/workbench): OSG in a native child window drawn by
# a render thread (or in a QOpenGLWidget), the scene built from snapshots, the simulation
# worker thread and the main window.
pkg_check_modules(OSG REQUIRED IMPORTED_TARGET openscenegraph-osgViewer openscenegraph-osgGA
                  openscenegraph-osgDB openscenegraph-osgUtil openscenegraph-osg openthreads)
add_library(hexgui STATIC
  scene/osg_view_widget.cpp
  scene/osg_view_surfaces.cpp
  scene/osg_renderer.cpp
  scene/render_thread.cpp
  scene/robot_scene.cpp
  scene/fly_geometry.cpp
  scene/scene_overlays.cpp
  workbench/sim_worker.cpp
  workbench/sim_worker_recording.cpp
  workbench/worker_commands.cpp
  workbench/workbench_controller.cpp
  workbench/control_panel.cpp
  workbench/plot_docks.cpp
  workbench/motor_map_panel.cpp
  workbench/exports.cpp
  workbench/background_writer.cpp
  workbench/work_thread.cpp
  workbench/map_prelearner.cpp
  workbench/video_recorder.cpp
  workbench/cnn_panel.cpp
  workbench/stability_bound_label.cpp
  workbench/timeline_bar.cpp
  workbench/replay.cpp
  workbench/replay_mode.cpp
  workbench/compare_panel.cpp
  workbench/file_dialog_warmup.cpp
  workbench/main_window.cpp
  workbench/main_window_actions.cpp
  workbench/main_window_recordings.cpp
  workbench/main_window_parameters.cpp
  workbench/parameter_inspector.cpp
  workbench/study_dialog.cpp
  workbench/study_runner.cpp
  workbench/main_window_scene.cpp
)
target_link_libraries(hexgui PUBLIC hexplots hexlab Qt5::Widgets PkgConfig::OSG PRIVATE hexafly_options)
