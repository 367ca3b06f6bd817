# Rays through the world for the Kinect: the rasteriser (the product's primary visibility), the
# Embree caster (its segments, and the reference), the Bullet caster (the slow reference) and the
# sensor's environment built from a world and its lighting.
add_library(corridor_casting
  bullet_ray_caster.cpp
  caster_boxes.cpp
  embree_ray_caster.cpp
  raster_faces.cpp
  raster_ray_caster.cpp
  kinect_environment.cpp
  sun_patches.cpp
)
target_include_directories(corridor_casting PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(corridor_casting SYSTEM PRIVATE ${BULLET_INCLUDE_DIRS})
target_link_libraries(corridor_casting PUBLIC corridor_physics corridor_spec corridor_geometry
                                              corridor_sensors
                                       PRIVATE ${BULLET_LIBRARIES} embree corridor_warnings)
# The normals of a packet's hits are computed for all its lanes at once: -O3 in every build type,
# no errno or trap semantics on sqrt and division, and no FMA, so that the loop vectorises with the
# same values in every clone.
set_source_files_properties(embree_ray_caster.cpp PROPERTIES COMPILE_OPTIONS
  "-O3;-fno-math-errno;-fno-trapping-math;-ffp-contract=off")
# The z-buffer's per-pixel arithmetic is plain IEEE float and double, without FMA, so that every
# CPU and every vector width the compiler picks gives the same bits.
set_source_files_properties(raster_faces.cpp raster_ray_caster.cpp PROPERTIES COMPILE_OPTIONS
  "-O3;-fopenmp-simd;-fno-math-errno;-fno-trapping-math;-ffp-contract=off;$<$<CXX_COMPILER_ID:Clang>:-Wno-pass-failed>")
