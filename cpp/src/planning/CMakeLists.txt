# Sources of the planning part of actmap_core (listed explicitly).
target_sources(actmap_core PRIVATE)
