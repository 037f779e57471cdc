# The one address of robot control: bridges attach here and robot clients
# (Pick, ListRobots, EmergencyStop) call here, e.g.
#   graspctl --server graspd-robot.graspd.svc.cluster.local:50051 estop --robot cell-1
# A ClusterIP Service in front of exactly one pod (deployment.yaml), so every
# call of every client reaches the process the bridge is attached to.
apiVersion: v1
kind: Service
metadata:
  name: graspd-robot
  namespace: graspd
  labels:
    app.kubernetes.io/name: graspd
    app.kubernetes.io/component: robot-control
spec:
  type: ClusterIP
  selector:
    app.kubernetes.io/name: graspd
    app.kubernetes.io/component: robot-control
  ports:
    - name: grpc
      port: 50051
      targetPort: grpc
      protocol: TCP
      appProtocol: grpc
    - name: metrics
      port: 9464
      targetPort: metrics
      protocol: TCP
