# Training code (docs/training.md). The corpus builder and the unknown-word map need no libtorch
# and are built always, so tests/training checks the corpus (its leak control included) in every
# build. The trainer is the only place that includes libtorch: built with -DL2L_TRAINING=ON;
# needs libtorch-dev (and libopenblas0-openmp as the BLAS for speed).
add_library(l2l_training STATIC lifted_corpus.cc macro_factors.cc oov_map.cc)
target_include_directories(l2l_training PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/..")
target_link_libraries(l2l_training PUBLIC l2l_nlp l2l_data l2l_model l2l_automata)
if(L2L_TRAINING)
  find_package(Torch REQUIRED)
  add_library(l2l_trainer STATIC trainer.cc)
  target_link_libraries(l2l_trainer PUBLIC l2l_training PRIVATE ${TORCH_LIBRARIES})
  # The app gets `lang2ltl train` only in training builds.
  target_link_libraries(lang2ltl PRIVATE l2l_trainer)
  target_compile_definitions(lang2ltl PRIVATE L2L_HAVE_TRAINING=1)
  # A driver that needs only training/ and the stages it uses.
  add_executable(l2l-train train_main.cc)
  target_link_libraries(l2l-train PRIVATE l2l_trainer)
  set_target_properties(l2l-train PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}")
endif()
