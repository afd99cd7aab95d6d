target_sources(baseplan_core PRIVATE
  session_loader.cpp
)
