# estimation/sun — filled by its module (see estimation/README.md)
