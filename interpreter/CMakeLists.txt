# owned by the interpreter stage
