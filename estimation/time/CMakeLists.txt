# estimation/time — filled by its module (see estimation/README.md)
