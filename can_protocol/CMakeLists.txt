# can_protocol: see README.md
