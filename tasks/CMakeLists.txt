hierarch_add_plugin(tasks SOURCES
  cartesian_task.cpp
  posture_task.cpp
  com_task.cpp
  momentum_task.cpp
  wrench_task.cpp
  force_task.cpp
  tasks_plugin.cpp)
