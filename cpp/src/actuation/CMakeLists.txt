# Sources of the actuation part of actmap_core (listed explicitly).
target_sources(actmap_core PRIVATE)
