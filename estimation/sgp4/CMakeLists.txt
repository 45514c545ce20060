# estimation/sgp4 — filled by its module (see estimation/README.md)
