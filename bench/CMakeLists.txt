# owned by the bench stage
