# owned by the render stage
