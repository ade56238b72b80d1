"""The structure room: tower bending modes (blade modes come with the per-blade rotor)."""
