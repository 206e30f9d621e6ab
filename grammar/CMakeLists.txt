# owned by the grammar stage
