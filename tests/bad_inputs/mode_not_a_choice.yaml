control: {mode: sideways}
