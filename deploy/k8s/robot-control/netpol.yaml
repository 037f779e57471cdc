# Who may connect to the robot-control pod: gRPC (50051) from bridges (pods
# labelled graspd.io/bridge: "true") and robot clients (graspd.io/client:
# "true"), in any namespace; both still need TLS and a token. Metrics (9464)
# only from the namespace "monitoring".
apiVersion: networking.k8s.io/v1
kind: NetworkPolicy
metadata:
  name: graspd-robot
  namespace: graspd
  labels:
    app.kubernetes.io/name: graspd
    app.kubernetes.io/component: robot-control
spec:
  podSelector:
    matchLabels:
      app.kubernetes.io/name: graspd
      app.kubernetes.io/component: robot-control
  policyTypes: ["Ingress"]
  ingress:
    - from:
        - namespaceSelector: {}
          podSelector:
            matchLabels:
              graspd.io/bridge: "true"
        - namespaceSelector: {}
          podSelector:
            matchLabels:
              graspd.io/client: "true"
      ports:
        - port: grpc
          protocol: TCP
    - from:
        - namespaceSelector:
            matchLabels:
              kubernetes.io/metadata.name: monitoring
      ports:
        - port: metrics
          protocol: TCP
