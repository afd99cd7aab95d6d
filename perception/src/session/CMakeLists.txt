target_sources(baseplan_perception PRIVATE
  session_recorder.cpp
)
