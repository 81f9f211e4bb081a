robot: {tool: MODELS/}
