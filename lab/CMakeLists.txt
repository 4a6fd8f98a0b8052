# hexlab: what drives the engine: the parameter registry and the named models, the experiment
# runners, checkpoints and run summaries, studies with their shards and merges, and the paper
# report. Links hexphys; no Qt (the report's figures come from widgets/figures through an
# interface, lab/report/report_figures.h).
add_library(hexlab STATIC
  console_progress.cpp
  registry/experiment_kind.cpp
  registry/experiment_spec.cpp
  registry/registry.cpp
  registry/registry_physics.cpp
  registry/registry_learning.cpp
  registry/models.cpp
  registry/scenario.cpp
  registry/live_params.cpp
  runners/cpg_experiment.cpp
  runners/run_summary.cpp
  runners/blow_up_recovery.cpp
  runners/prelearning.cpp
  runners/run_experiment.cpp
  runners/walking_experiments.cpp
  runners/learning_experiments.cpp
  runners/learning_log.cpp
  runners/landscape_experiment.cpp
  runners/run_checkpoint.cpp
  studies/study.cpp
  parallel_for.cpp
  result_folder.cpp
  studies/study_files.cpp
  studies/study_maps.cpp
  studies/study_resume.cpp
  studies/study_stats.cpp
  studies/study_curves.cpp
  studies/merge_results.cpp
  studies/landscape_seeds.cpp
  report/paper_report.cpp
  report/report_experiments.cpp
  report/report_comparison.cpp
  report/report_ladder.cpp
  report/report_landscape.cpp
  envs/speed_control_env.cpp
  envs/motor_map_agent.cpp
)
target_link_libraries(hexlab PUBLIC hexphys PRIVATE Boost::headers hexafly_options)
