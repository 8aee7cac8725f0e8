# The paper's acquisition (II.B.1): frames → background subtraction → Kalman tracking → a metric
# RawCurve; curves from drawings. The only room that uses OpenCV (acquire/README.md); it depends on
# retarget/ and never on engine/. Its entry points (acquisition.h, capture_rig.h,
# drawing_curve.h, acquire_options.h) take no OpenCV types, so the command line does not see
# OpenCV either; targets that use the other headers link CROWD_OPENCV_TARGETS themselves.
file(GLOB acquire_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")

find_package(OpenCV 4.6 REQUIRED COMPONENTS core imgproc imgcodecs video videoio ximgproc)
add_library(crowd_opencv INTERFACE)
target_include_directories(crowd_opencv SYSTEM INTERFACE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(crowd_opencv INTERFACE opencv_core opencv_imgproc opencv_imgcodecs opencv_video opencv_videoio
                                             opencv_ximgproc)

add_library(crowd_acquire STATIC ${acquire_sources})
target_include_directories(crowd_acquire PUBLIC "$<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>" "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>")
set_target_properties(crowd_acquire PROPERTIES EXPORT_NAME acquire)
set_target_properties(crowd_opencv PROPERTIES EXPORT_NAME opencv)
target_link_libraries(crowd_acquire PUBLIC crowd_retarget PRIVATE crowd_opencv crowd_warnings)
