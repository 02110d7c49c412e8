if(NOT TARGET phigs::vtk)
  return()
endif()
phigs_add_test(test_vtk_workstation SOURCES test_vtk_workstation.cpp LIBS phigs::vtk)
