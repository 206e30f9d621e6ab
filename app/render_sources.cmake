# Render-side commands (owned by the render driver). Until they exist, stubs keep the binary
# linking and say plainly that rendering is not available.
target_sources(snell_app PRIVATE render_stub.cpp)
