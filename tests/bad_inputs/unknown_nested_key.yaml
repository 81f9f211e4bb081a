control: {mod: manual}
