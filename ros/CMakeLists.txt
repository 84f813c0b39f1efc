# ros/: the robot from ROS 1 (`--robot ros`, docs/robot.md): handloco::RobotLink over tf2,
# the operator's view published back. Debian bookworm's ROS 1 (scripts/packages.txt, group ros).
# roscpp through the catkin CMake config Debian installs (roscpp_INCLUDE_DIRS, roscpp_LIBRARIES,
# its dependencies' included). tf2, tf2_ros and the message headers are found directly: their
# configs pull in message_generation and with it catkin's whole build setup (a devel space, test
# targets, the package.xml parser run on whatever python3 is first on PATH), which this project
# must not get.
# Only this library sees ROS: its public header includes core's headers alone, so the app links
# handloco_ros and needs no ROS include folder.
find_package(roscpp REQUIRED NO_MODULE)
find_package(Threads REQUIRED)
foreach(entry IN ITEMS tf2_ros:libtf2-ros-dev tf2:libtf2-dev)
  string(REPLACE ":" ";" parts ${entry})
  list(GET parts 0 name)
  list(GET parts 1 package)
  find_library(HANDLOCO_ROS_${name}_LIBRARY ${name} DOC "lib${name} (Debian ${package})")
  if(NOT HANDLOCO_ROS_${name}_LIBRARY)
    message(FATAL_ERROR "HANDLOCO_WITH_ROS: lib${name} not found (Debian ${package}; scripts/setup --ros)")
  endif()
endforeach()
set(ros_include_dirs ${roscpp_INCLUDE_DIRS})
foreach(entry IN ITEMS tf2_ros/buffer.h:libtf2-ros-dev tf2/exceptions.h:libtf2-dev tf2_msgs/TFMessage.h:libtf2-msgs-dev
                       geometry_msgs/PoseStamped.h:libgeometry-msgs-dev)
  string(REPLACE ":" ";" parts ${entry})
  list(GET parts 0 header)
  list(GET parts 1 package)
  string(MAKE_C_IDENTIFIER ${header} id)
  find_path(HANDLOCO_ROS_${id}_DIR ${header} DOC "the folder holding ${header} (Debian ${package})")
  if(NOT HANDLOCO_ROS_${id}_DIR)
    message(FATAL_ERROR "HANDLOCO_WITH_ROS: ${header} not found (Debian ${package}; scripts/setup --ros)")
  endif()
  list(APPEND ros_include_dirs ${HANDLOCO_ROS_${id}_DIR})
endforeach()

# The roscpp side, RosNode (src/ros_node.hpp), in C++17: Debian's generated message headers
# name std::allocator<void>::rebind, which C++20 removed. Nothing of handloco's is included
# there; its header holds no ROS type.
add_library(handloco_ros_node OBJECT
  src/ros_node.cpp       # ros::init, the master, tf2's buffer and listener, the view's publishers
  src/master_probe.cpp   # is the master there (a TCP connect with a deadline)
)
set_target_properties(handloco_ros_node PROPERTIES CXX_STANDARD 17 POSITION_INDEPENDENT_CODE ON)
# SYSTEM: ROS's headers are not held to -Wpedantic and -Werror (Debian's are in /usr/include,
# already a system folder, and the configs then list none; xmlrpcpp's is not).
list(REMOVE_DUPLICATES ros_include_dirs)
target_include_directories(handloco_ros_node SYSTEM PRIVATE ${ros_include_dirs})
target_link_libraries(handloco_ros_node PRIVATE Eigen3::Eigen)
handloco_warnings(handloco_ros_node)

add_library(handloco_ros
  src/ros_robot_link.cpp      # the link: worker thread, lookups, the session clock, the views queued
  src/view_frames.cpp         # the frame arithmetic and the session clock's mapping to ROS time
  src/duration_histogram.cpp  # the lookup times' median in fixed memory
)
add_library(handloco::ros ALIAS handloco_ros)
set_target_properties(handloco_ros PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(handloco_ros PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(handloco_ros PUBLIC handloco::core
  PRIVATE handloco_ros_node ${HANDLOCO_ROS_tf2_ros_LIBRARY} ${HANDLOCO_ROS_tf2_LIBRARY} ${roscpp_LIBRARIES} Threads::Threads)
handloco_warnings(handloco_ros)
