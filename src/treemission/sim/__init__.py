"""MuJoCo: model folders (:mod:`.mjcf`), kinematic replay (:mod:`.replay`) and the
headless OpenGL backend (:mod:`.gl`)."""
