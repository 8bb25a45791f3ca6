# install_and_find_package: cmake --install, then a consumer project with find_package.
add_test(NAME install_and_find_package
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/checks/install_consumer.sh ${CMAKE_BINARY_DIR}
          ${CMAKE_CURRENT_SOURCE_DIR}/install_consumer ${CMAKE_CURRENT_BINARY_DIR}/install_consumer_scratch)
set_tests_properties(install_and_find_package PROPERTIES LABELS "${PROJECT_NAME}")
