# Trial videos: OSMesa views encoded to MP4 with FFmpeg's libraries (Debian's libavcodec links
# libx264). FFmpeg stays PRIVATE: no FFmpeg type reaches a header (the tests decode videos
# with it, hence GLOBAL).
find_package(PkgConfig REQUIRED)
pkg_check_modules(CORRIDOR_FFMPEG REQUIRED IMPORTED_TARGET GLOBAL libavcodec libavformat libswscale
                  libavutil)

add_library(corridor_video trial_video.cpp video_encoder.cpp)
target_include_directories(corridor_video PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(corridor_video PUBLIC corridor_render corridor_experiment
                                     PRIVATE PkgConfig::CORRIDOR_FFMPEG corridor_warnings)
