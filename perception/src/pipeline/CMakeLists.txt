target_sources(baseplan_perception PRIVATE
  session_perception.cpp
  session_plan.cpp
)
