# import modopt: the pytest suite of python/tests against the module in the build tree.
add_test(NAME python_module
  COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/python/tests)
set_tests_properties(python_module PROPERTIES ENVIRONMENT
  "PYTHONPATH=${PROJECT_BINARY_DIR}/python;MODOPT_CLI=$<TARGET_FILE:modopt>;MODOPT_DATA_DIR=${PROJECT_SOURCE_DIR}/data")
add_test(NAME python_readme_example
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/readme_example.sh ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/README.md
          ${PROJECT_SOURCE_DIR}/data ${CMAKE_CURRENT_BINARY_DIR}/readme-python)
set_tests_properties(python_readme_example PROPERTIES ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python")
# The README's five-minute tour (command line, then modopt.plot) runs verbatim.
add_test(NAME readme_tour
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/readme_tour.sh ${PROJECT_SOURCE_DIR}/README.md ${PROJECT_BINARY_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/readme-tour)
set_tests_properties(readme_tour PROPERTIES ENVIRONMENT "OPENBLAS_NUM_THREADS=1" PASS_REGULAR_EXPRESSION "README tour: ok")
add_test(NAME python_quickstart
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/python/quickstart.py
          --out ${CMAKE_CURRENT_BINARY_DIR}/python-quickstart.png)
set_tests_properties(python_quickstart PROPERTIES ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python"
                     PASS_REGULAR_EXPRESSION "SubGroup is \\+0\\.105 % from the optimum")

# `pip install .` into a fresh venv (pyproject.toml, setup.py): import, search, uninstall. Two
# build jobs; ccache, when present, reuses the main build's objects.
add_test(NAME python_pip_install
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/pip_install.sh ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/pip-install)
set_tests_properties(python_pip_install PROPERTIES ENVIRONMENT "CMAKE_BUILD_PARALLEL_LEVEL=2"
                     PASS_REGULAR_EXPRESSION "pip install: ok" TIMEOUT 2400)

# The notebooks of examples/notebooks run headless (nbclient, ipykernel) so that they cannot rot.
add_test(NAME notebook_tour
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run_notebook.py
          ${PROJECT_SOURCE_DIR}/examples/notebooks/tour.ipynb ${CMAKE_CURRENT_BINARY_DIR}/notebooks 2)
set_tests_properties(notebook_tour PROPERTIES ENVIRONMENT
  "PYTHONPATH=${PROJECT_BINARY_DIR}/python;PYDEVD_DISABLE_FILE_VALIDATION=1"
  PASS_REGULAR_EXPRESSION "notebook ran: tour.ipynb")
