# rig_replay: the index, the playhead and the player on logs written by the test itself (a fake
# wall clock; no network). rig-replay with real processes: tests/integration/evidence_replay.sh.
rig_add_test(replay_test SOURCES replay_test.cc LIBS rig_replay rig_replay_app LABELS evidence)
