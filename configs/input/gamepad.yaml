# Gamepad mapping of operator-console (read by operator-console/console/input_mapping.cc;
# input_mapping.h documents every key). Control names are SDL GameController names. SDL reads
# a stick pulled back (toward the operator) as positive Y; as on crane levers, pulling back
# raises the hook and the boom, hence sign 1 on the Y axes. SDL reads stick left as negative X:
# sign -1 on slew.
# deadzone: fraction of full deflection that reads as neutral (0..0.9).
# expo: 0 linear .. 1 cubic; more expo = finer control near neutral, full speed unchanged.
gamepad:
  axes:
    hoist_up:       {control: lefty,  sign: 1,  deadzone: 0.10, expo: 0.4}   # left stick back = hook up
    slew_left:      {control: leftx,  sign: -1, deadzone: 0.10, expo: 0.4}   # left stick left = slew left
    boom_up:        {control: righty, sign: 1,  deadzone: 0.10, expo: 0.3}   # right stick back = boom up
    travel_forward: {control: rightx, sign: 1,  deadzone: 0.15, expo: 0.3}   # right stick right = travel forward
  buttons:
    dead_man: rightshoulder   # hold to enable motions (like the keyboard's Space)
    e_stop: back              # press latches the e-stop; a second press changes nothing
    e_stop_reset: start       # hold 1 s to reset the e-stop, then re-arm at neutral
    claim: y                  # press to claim this station's crane
    tie: a                    # press: rigging_tie request (0.5 s)
    release: b                # press: rigging_release request (0.5 s)
