robot: {model: MODELS/broken.xml}
