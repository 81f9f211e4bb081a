robot: {model: /nonexistent/pa10.xml}
