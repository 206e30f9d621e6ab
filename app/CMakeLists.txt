# owned by the app stage
