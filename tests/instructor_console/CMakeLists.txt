# The instructor's action parser and lesson scripts (no LCM).
rig_add_test(instructor_lesson_test SOURCES lesson_test.cc LIBS instructor_lib LABELS instructor)
