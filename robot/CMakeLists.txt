# The Khepera arena (robot/); nothing is built here yet.
