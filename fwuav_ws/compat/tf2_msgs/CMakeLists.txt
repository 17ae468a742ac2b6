cmake_minimum_required(VERSION 3.16)
project(tf2_msgs)

# The interface of the distribution's tf2_msgs that fwuav publishes (/tf, /tf_static), for machines
# without it (fwuav_ws/compat/README.md).
find_package(ament_cmake REQUIRED)
find_package(rosidl_default_generators REQUIRED)
find_package(geometry_msgs REQUIRED)
find_package(builtin_interfaces REQUIRED)

rosidl_generate_interfaces(${PROJECT_NAME}
  "msg/TFMessage.msg"
  DEPENDENCIES builtin_interfaces geometry_msgs
)

ament_export_dependencies(rosidl_default_runtime)
ament_package()
