# modopt_add_layer(NAME source...): library modopt_NAME, alias modopt::NAME, public include/,
# installed and exported. Each layer's CMakeLists then only states its dependencies.
function(modopt_add_layer name)
  add_library(modopt_${name} ${ARGN})
  add_library(modopt::${name} ALIAS modopt_${name})
  set_target_properties(modopt_${name} PROPERTIES EXPORT_NAME ${name})
  target_compile_features(modopt_${name} PUBLIC cxx_std_17)
  target_include_directories(modopt_${name} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  install(TARGETS modopt_${name} EXPORT modoptTargets)
  install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endfunction()
