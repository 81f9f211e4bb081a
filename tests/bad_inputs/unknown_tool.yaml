robot: {tool: hammer}
