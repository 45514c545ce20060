# control/bdot
