# The instructor's action parser and lesson scripts (no LCM).
rig_add_test(instructor_lesson_test SOURCES lesson_test.cc LIBS instructor_lib LABELS instructor)
# The window's session view and fault form (no display needed).
rig_add_test(instructor_session_view_test SOURCES session_view_test.cc LIBS instructor_ui LABELS instructor)
