robot: {model: MODELS/}
