"""MuJoCo: model folders (:mod:`.mjcf`), kinematic replay (:mod:`.replay`), batch replay on
MuJoCo Warp (:mod:`.batch`) and the headless OpenGL backend (:mod:`.gl`)."""
