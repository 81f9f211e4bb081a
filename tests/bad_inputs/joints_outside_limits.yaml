start: {joints_deg: [0, 15, 100, 0, 170, -90]}
