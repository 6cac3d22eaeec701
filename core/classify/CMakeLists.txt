# The classifiers (TAM, COP_W, ANN, off feet, post-filter), the per-sample pipeline, and their
# training and evaluation (with ApEn, surrogates and Garson). Never the simulator.
insoled_library(insoled_classify core/classify
  SOURCES
    ann.cpp
    ann_training.cpp
    apen.cpp
    cop_w_ceiling.cpp
    cop_w_threshold.cpp
    evaluation.cpp
    force_augmentation.cpp
    garson.cpp
    make_classifier.cpp
    off_feet.cpp
    post_filter.cpp
    run_bridge.cpp
    step_gate.cpp
    step_veto.cpp
    sample_pipeline.cpp
    surrogate.cpp
    tam.cpp
    training.cpp
  DEPS insoled_signal insoled_recording insoled_wire insoled_insole insoled_base Eigen3::Eigen)
