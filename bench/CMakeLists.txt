# Benchmarks (Google Benchmark targets here; scripts timing whole commands sit next to them:
# run-all, compare_povray.py, parse_bench.sh).
find_package(benchmark QUIET)
if(TARGET benchmark::benchmark)
    # The ray-tracing core: sphereflake BVH build, rays per second.
    add_executable(render_core_bench render_core_bench.cpp)
    target_link_libraries(render_core_bench PRIVATE snell_render snell_options
        benchmark::benchmark)
endif()
