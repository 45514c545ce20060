# estimation/igrf — filled by its module (see estimation/README.md)
