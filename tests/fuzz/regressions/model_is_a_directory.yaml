robot: {model: /tmp/,c/tests/bad_inarm.xml}
