robot: {model: MODELS/no_arm.xml}
