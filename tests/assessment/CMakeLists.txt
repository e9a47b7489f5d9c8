# The lift assessment: the grading rules on figures stated here, the weights file, and an
# examiner's reading of scripted good and bad lifts with real ODE.
rig_add_test(assessment_test SOURCES assessment_test.cc LIBS rig_assessment physics_proc_lib LABELS instructor)
